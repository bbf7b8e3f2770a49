#include "app/checkpoint.hpp"

#include <zlib.h>

#include <fstream>
#include <sstream>

#include "io/atomic_file.hpp"

namespace otm {

namespace {

constexpr const char* kMagic = "otmsoil checkpoint";

// A new field of Nodes, Points or ShapeTable must be written too: these sizes fail to compile
// until state_fields knows it.
static_assert(sizeof(Nodes) == sizeof(std::size_t) + 36 * sizeof(Array));
static_assert(sizeof(Points) ==
              sizeof(std::size_t) + 48 * sizeof(Array) + sizeof(std::vector<std::int8_t>));
// (previous_N, previous_dNdx, previous_dNdy are scratch of a build; reused_points the last
// build's count.)
static_assert(sizeof(ShapeTable) == 8 * sizeof(std::vector<int>) + 6 * sizeof(std::vector<double>) +
                                        sizeof(StiffestPoint) + sizeof(long));

std::uint32_t crc32_of(const char* data, std::size_t size, std::uint32_t start = 0) {
  uLong crc = start;
  while (size > 0) {
    const uInt chunk = static_cast<uInt>(std::min<std::size_t>(size, 1u << 30));
    crc = crc32(crc, reinterpret_cast<const Bytef*>(data), chunk);
    data += chunk;
    size -= chunk;
  }
  return static_cast<std::uint32_t>(crc);
}

std::string read_whole_file(const std::string& path, bool& ok) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  ok = static_cast<bool>(in) || in.eof();
  return s.str();
}

// The fields of each part of the State, one list for both directions (io/archive.hpp).
template <class Archive, class Table>
void shape_table_fields(Archive& ar, Table& t) {
  ar(t.offset, t.node, t.node_offset, t.node_entry, t.node_entry_point, t.previous_offset,
     t.previous_node, t.fallback_points, t.N, t.dNdx, t.dNdy, t.stiffest);
}

template <class Archive, class Search>
void neighbour_search_fields(Archive& ar, Search& search) {
  NeighbourSearch::Snapshot snapshot;
  if constexpr (!Archive::loading) snapshot = search.snapshot();
  ar(snapshot.x_built, snapshot.y_built, snapshot.x, snapshot.y, snapshot.built, snapshot.rebuilds);
  if constexpr (Archive::loading) search.restore(snapshot);
}

}  // namespace

std::uint64_t write_checkpoint(const std::string& path, const Scene& scene,
                               const BinaryWriter& body) {
  BinaryWriter payload;
  payload.put(scene.file);
  payload.put(scene.resolved_json);
  payload.put(static_cast<std::uint64_t>(scene.input_files.size()));
  for (const std::string& file : scene.input_files) {
    bool ok = false;
    const std::string bytes = read_whole_file(file, ok);
    if (!ok) throw std::runtime_error("cannot read " + file + " for the checkpoint");
    payload.put(file);
    payload.put(static_cast<std::uint64_t>(bytes.size()));
    payload.put(crc32_of(bytes.data(), bytes.size()));
  }
  const std::string& b = payload.bytes();
  BinaryWriter file;
  file.put(std::string(kMagic));
  file.put(kCheckpointFormat);
  const std::uint64_t size = b.size() + body.bytes().size();
  file.put(size);
  file.put(crc32_of(body.bytes().data(), body.bytes().size(), crc32_of(b.data(), b.size())));
  std::string bytes = file.bytes();
  bytes += b;
  bytes += body.bytes();
  write_atomically(path, bytes);
  return bytes.size();
}

CheckpointScene read_checkpoint(const std::string& path, std::string& bytes,
                                std::size_t& body_offset) {
  bool ok = false;
  bytes = read_whole_file(path, ok);
  if (!ok || bytes.empty())
    throw CheckpointError(path +
                          ": no checkpoint (run with output.checkpoint_every or "
                          "output.checkpoint_interval, or interrupt a run with Ctrl-C)");
  BinaryReader header(bytes.data(), bytes.size(), path);
  std::string magic;
  try {
    header.get(magic);
  } catch (const CheckpointError&) {
    magic.clear();
  }
  if (magic != kMagic) throw CheckpointError(path + ": not an otmsoil checkpoint");
  const auto format = header.get<std::uint32_t>();
  if (format != kCheckpointFormat)
    throw CheckpointError(path + ": checkpoint format " + std::to_string(format) +
                          (format < kCheckpointFormat ? ", written by an earlier otmsoil" : "") +
                          "; this otmsoil reads format " + std::to_string(kCheckpointFormat) +
                          " only (run the scene again)");
  const auto size = header.get<std::uint64_t>();
  const auto crc = header.get<std::uint32_t>();
  const std::size_t start = header.position();
  if (bytes.size() - start != size)
    throw CheckpointError(path + ": truncated (" + std::to_string(bytes.size() - start) +
                          " bytes of payload, the header says " + std::to_string(size) + ")");
  if (crc32_of(bytes.data() + start, bytes.size() - start) != crc)
    throw CheckpointError(path + ": corrupted (its CRC-32 does not match)");
  BinaryReader in(bytes.data() + start, bytes.size() - start, path);
  CheckpointScene scene;
  in.get(scene.scene_file);
  in.get(scene.scene_json);
  const auto files = in.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < files; ++k) {
    std::string file;
    in.get(file);
    const auto file_size = in.get<std::uint64_t>();
    const auto file_crc = in.get<std::uint32_t>();
    bool read = false;
    const std::string now = read_whole_file(file, read);
    if (!read || now.size() != file_size || crc32_of(now.data(), now.size()) != file_crc)
      throw CheckpointError(path + ": the scene's input file " + file +
                            (read ? " has changed since the checkpoint" : " cannot be read"));
  }
  body_offset = start + in.position();
  return scene;
}

template <class Archive, class S>
void state_fields(Archive& ar, S& s) {
  ar.count(s.nodes.count, "nodes");
  for (auto* array : s.nodes.arrays()) ar(*array);
  ar.count(s.points.count, "material points");
  for (auto* array : s.points.arrays()) ar(*array);
  ar(s.points.return_mode);
  shape_table_fields(ar, s.shape);
  neighbour_search_fields(ar, s.search);
  CandidateLists::fields(ar, s.candidates);
  ar(s.integration.xi_x, s.integration.xi_y, s.integration.bound);
  ar(s.pressure_parts.nodal, s.pressure_parts.local);
  ar(s.time, s.step, s.reconnect_fallback_point_steps, s.first_reconnect_fallback_step,
     s.reused_point_steps);
}

template void state_fields(ArchiveWriter&, const State&);
template void state_fields(ArchiveReader&, State&);

}  // namespace otm
