// Stop requests (Ctrl-C, SIGTERM) honoured during set-up: the program registers the flag its signal
// handler sets; the long loops of the set-up (the particle lattices and the overlap checks, the
// engine's first sweep, a study's plan, `check --estimate`'s timed steps) call poll_stop(), which
// throws Interrupted once the flag is set. The time loop reads the flag itself (engine/run.hpp) and
// stops after writing the current state.
#pragma once
#include <atomic>

#include "froude/core/error.hpp"

namespace froude {

// Registers the flag (nullptr: none; the default).
void set_stop_flag(const std::atomic<bool>* flag);
bool stop_requested();
// Throws Interrupted("interrupted during <during>") when a stop was requested. Serial code only (not
// inside an OpenMP region).
void poll_stop(const char* during);

}  // namespace froude
