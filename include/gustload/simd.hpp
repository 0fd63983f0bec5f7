// Instruction sets of the vector kernels (batch.hpp, streaming.hpp).
//
// One binary serves every x86-64: each kernel is compiled once per instruction set from one
// source and the widest the CPU runs is picked at run time (no -march=native). Forcing a narrower
// one is for tests of every instantiation and for benchmarks.
#pragma once

namespace gustload {

enum class InstructionSet {
  automatic,  ///< the widest this CPU runs
  x86_64_v4,  ///< AVX-512 (F, BW, DQ, VL): 8 doubles per vector
  x86_64_v3,  ///< AVX2 + FMA: 4 doubles per vector
  baseline,   ///< SSE2, every x86-64: 2 doubles per vector
};

const char* to_string(InstructionSet isa);

/// Whether this CPU runs `isa` (automatic and baseline: always).
bool cpu_supports(InstructionSet isa);

/// automatic resolved to the widest this CPU runs; others returned as they are after checking
/// the CPU has them (InputError naming `what` otherwise).
InstructionSet resolve_instruction_set(InstructionSet isa, const char* what);

}  // namespace gustload
