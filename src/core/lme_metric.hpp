// The metric B of an LME prior p_a ∝ exp(-d_a^T B d_a + lambda . d_a) (reference §6.5): a
// symmetric positive definite 2x2 tensor [1/m^2] per material point, and the rules that move it
// with the point.
//   isotropic:   B = (gamma / h0^2) I, fixed (Arroyo & Ortiz 2006).
//   deformation: B <- dF^-T B dF^-1 every step, so B = (gamma / h0^2) (F F^T)^-1: affine
//                covariant, under a homogeneous deformation the shape functions are exactly
//                those of the reference configuration.
//   elastic:     B = (gamma / h0^2) R0 (b^e)^-1 R0 from the point's elastic left Cauchy-Green
//                tensor, R0 = (b^e at the reference configuration)^(1/2) (I for a stress-free
//                start): the deformation metric while the point is elastic, bounded by the yield
//                surface once it flows. Its size is then held within a factor c of the node
//                cloud's (bounded_size): a point that dilates or compacts plastically at a
//                cone's apex, with no bound on its volume change, keeps a support that covers
//                between 1/c and c times the nodes of its reference support.
#pragma once

#include <algorithm>
#include <cmath>

namespace otm {

enum class LmeMetric { isotropic, deformation, elastic };

struct Metric {
  double xx = 0.0, xy = 0.0, yy = 0.0;

  static Metric isotropic(double beta) { return {beta, 0.0, beta}; }
  double det() const { return xx * yy - xy * xy; }
  // Eigenvalues, smallest first.
  double smallest() const { return 0.5 * (xx + yy) - half_spread(); }
  double largest() const { return 0.5 * (xx + yy) + half_spread(); }
  // Eigenvalue ratio (>= 1): the squared aspect ratio of the support ellipse.
  double anisotropy() const { return largest() / smallest(); }

 private:
  double half_spread() const { return std::hypot(0.5 * (xx - yy), xy); }
};

// B' = M^T B M with M = dF^-1 (in-plane incremental deformation gradient dF).
inline Metric push_forward(const Metric& b, double fxx, double fxy, double fyx, double fyy) {
  const double inv_det = 1.0 / (fxx * fyy - fxy * fyx);
  const double mxx = fyy * inv_det, mxy = -fxy * inv_det, myx = -fyx * inv_det, myy = fxx * inv_det;
  // (B M) then M^T (B M).
  const double bmxx = b.xx * mxx + b.xy * myx, bmxy = b.xx * mxy + b.xy * myy;
  const double bmyx = b.xy * mxx + b.yy * myx, bmyy = b.xy * mxy + b.yy * myy;
  return {mxx * bmxx + myx * bmyx, mxx * bmxy + myx * bmyy, mxy * bmxy + myy * bmyy};
}

// scale * R (G)^-1 R for symmetric G (the in-plane elastic b^e) and R (the reference stretch).
inline Metric metric_of_stretch(double scale, double gxx, double gxy, double gyy, double rxx,
                                double rxy, double ryy) {
  const double inv_det = 1.0 / (gxx * gyy - gxy * gxy);
  const double ixx = gyy * inv_det, ixy = -gxy * inv_det, iyy = gxx * inv_det;
  // (G^-1 R) then R (G^-1 R).
  const double axx = ixx * rxx + ixy * rxy, axy = ixx * rxy + ixy * ryy;
  const double ayx = ixy * rxx + iyy * rxy, ayy = ixy * rxy + iyy * ryy;
  return {scale * (rxx * axx + rxy * ayx), scale * (rxx * axy + rxy * ayy),
          scale * (rxy * axy + ryy * ayy)};
}

// B scaled so that s = J sqrt(det B) / beta, the ratio of the node cloud's area (J) to the
// support's (1 / sqrt(det B), in units of beta), lies in [1 / c, c]: B unchanged where it does,
// else B s_bounded / s with s_bounded = clamp(s, 1 / c, c). Continuous in B and J; s = 1 for
// the deformation metric and for an elastic point of the elastic one.
inline Metric bounded_size(const Metric& b, double beta, double J, double max_size_ratio) {
  const double s = J * std::sqrt(b.det()) / beta;
  const double bounded = std::clamp(s, 1.0 / max_size_ratio, max_size_ratio);
  if (bounded == s) return b;
  const double f = bounded / s;
  return {f * b.xx, f * b.xy, f * b.yy};
}

// Principal square root of a symmetric positive definite 2x2 tensor:
// sqrt(G) = (G + sqrt(det G) I) / sqrt(tr G + 2 sqrt(det G)) (Cayley-Hamilton).
inline Metric square_root(double gxx, double gxy, double gyy) {
  const double s = std::sqrt(gxx * gyy - gxy * gxy);
  const double t = std::sqrt(gxx + gyy + 2.0 * s);
  return {(gxx + s) / t, gxy / t, (gyy + s) / t};
}

// Half-widths of the axis-aligned box around the ellipse d^T B d <= level:
// sqrt(level (B^-1)_xx) and sqrt(level (B^-1)_yy).
struct HalfWidths {
  double x, y;
};
inline HalfWidths support_half_widths(const Metric& b, double level) {
  const double inv_det = 1.0 / b.det();
  return {std::sqrt(level * b.yy * inv_det), std::sqrt(level * b.xx * inv_det)};
}

}  // namespace otm
