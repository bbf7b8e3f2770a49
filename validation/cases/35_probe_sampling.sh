# tier: validate full
# Probe sampling on the ZCB P4 column (input/README.md, output.probes "sample"): the amplitude
# |p|/q read by "nearest" and by "interpolate" probes at the 80 material points of the first
# cell column, against the u-w solution (validation/probe_sampling.py). The interpolated
# amplitudes must be free of the point-to-point zigzag (below a tenth of the nearest ones').
t0=$(date +%s)
json=$($py "$here/probe_sampling.py" "$otmsoil" "$results/probe_sampling")
t1=$(date +%s)
echo "$json"
plot probe_sampling.png
row "ZCB P4 probes" "interpolate: max abs(abs(p) - abs(p)_uw)/q, point by point" \
  "$(json_get "$json" interpolate pointwise_max_error)" 0.05 $((t1 - t0))
row "ZCB P4 probes" "zigzag interpolate / zigzag nearest" \
  "$($py -c "import json,sys; d=json.loads(sys.argv[1]); print('%.4g' % (d['interpolate']['zigzag'] / d['nearest']['zigzag']))" "$json")" \
  0.1 $((t1 - t0))
