// checkpoint.bin: what `otmsoil resume OUT_DIR` needs to continue a run byte for byte.
//
// Format (version kCheckpointFormat), little-endian as the machine writes it:
//   the text "otmsoil checkpoint" (length-prefixed), the format version (u32), the payload's
//   size (u64) and its CRC-32 (u32), then the payload: the scene's path and its resolved JSON
//   (after --set), each input file's path, size and CRC-32, and the run's parts in the order of
//   TimeLoop::fields (app/time_loop.cpp): the State (state_fields below), the scheme's own
//   state (explicit: the time step controller; implicit: the critical dt, the step to try
//   next, the Newton totals and the matrix of the kept factorisation), the energy monitor, the
//   guards (instability detector, smallest porosity), the probes' warm starts, the frame lists, the
//   loop counters, the geostatic stage's summary and the size of probes.csv. A checkpoint of
//   another format is refused with its number.
// A checkpoint is written beside its place and renamed over it, so the last complete one
// survives a kill at any moment.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/archive.hpp"
#include "scene/scene.hpp"
#include "step/state.hpp"

namespace otm {

inline constexpr std::uint32_t kCheckpointFormat = 5;
inline constexpr const char* kCheckpointFile = "checkpoint.bin";

struct CheckpointScene {
  std::string scene_file;  // the scene's path as given to `run`
  std::string scene_json;  // the scene after the --set overrides
};

// Writes the checkpoint at `path` with the scene header and the payload `body`; returns the
// file's size in bytes. Throws std::runtime_error on an I/O failure.
std::uint64_t write_checkpoint(const std::string& path, const Scene& scene,
                               const BinaryWriter& body);

// Reads and verifies a checkpoint: its version, its checksum, and that every input file still
// has the size and CRC-32 it had. Returns the scene header and leaves `bytes` holding the file
// and `body` positioned at the run's parts. Throws CheckpointError naming the file.
CheckpointScene read_checkpoint(const std::string& path, std::string& bytes,
                                std::size_t& body_offset);

// The fields of the evolving state (nodes, points, shape table, neighbour search, integration
// correction, time, step and counters), one list for saving (Archive = ArchiveWriter, S =
// const State) and for restoring into a state built from the same scene (ArchiveReader,
// State; throws CheckpointError if the sizes do not match it).
template <class Archive, class S>
void state_fields(Archive& ar, S& state);

}  // namespace otm
