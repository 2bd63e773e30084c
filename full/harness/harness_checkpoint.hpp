#pragma once
/// \file harness_checkpoint.hpp
/// The checkpoint of a harness run: what identifies the run (the case and loom-card files by path
/// and content hash, the pick range, the model size), the SimulationState to resume from, and the
/// step records written so far, so that a resumed run writes the whole efforts.csv.
///
/// Binary layout: the magic `HEDDLECK`, a format version (kCheckpointFormat), then the fields in
/// the order of encode_checkpoint. decode_checkpoint refuses another magic, another format version
/// and a truncated or overlong file with an InputError naming the file.
///
/// Example:
///   write_file_atomically(dir / "checkpoint.bin", encode_checkpoint(ck));
///   HarnessCheckpoint back = decode_checkpoint(read_file(dir / "checkpoint.bin"), "checkpoint.bin");
///   sim.resume_from(back.state);

#include <cstdint>
#include <string>
#include <vector>

#include "full/harness/harness_simulation.hpp"

namespace heddle::full {

inline constexpr std::uint32_t kCheckpointFormat = 7;

struct HarnessCheckpoint {
  std::string case_file;  ///< as given when the run started
  std::uint64_t case_hash = 0;
  std::string card_file;
  std::uint64_t card_hash = 0;
  int first_pick = 1, last_pick = -1;
  std::vector<int> columns;  ///< warp columns run (1-based, `--columns`); empty: all of the case's
  int dofs = 0;
  SimulationState state;
  std::vector<StepRecord> records;
};

std::string encode_checkpoint(const HarnessCheckpoint& ck);
HarnessCheckpoint decode_checkpoint(const std::string& bytes, const std::string& source);

/// FNV-1a 64-bit hash of a file's bytes: tells whether a case changed since its checkpoint.
std::uint64_t content_hash(const std::string& bytes);

}  // namespace heddle::full
