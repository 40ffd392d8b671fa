#pragma once
// The process's peak resident set so far (Linux getrusage), for the memory
// figures `compile --json` and `info --json` report (docs/maps-and-scenarios.md,
// "Size limits"). Tools only: the runtime library does not measure itself.
#include <cstdint>

namespace foresight::cli {

// Bytes; 0 where the platform does not say.
std::int64_t peak_resident_bytes();

}  // namespace foresight::cli
