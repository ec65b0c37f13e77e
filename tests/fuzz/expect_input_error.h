#pragma once

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "io/input_error.h"

namespace hypark::fuzz {

/// Runs `read` on one fuzz input. An InputError is how a reader refuses broken
/// input, so it is an expected outcome; any other exception means the reader
/// let the input through to code that does not expect it. That is a bug:
/// print it and abort, so libFuzzer (and the replay driver) report the input.
template <class Read>
void expectOnlyInputError(Read&& read) {
  try {
    read();
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: unexpected exception (not an InputError): %s\n", e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz: unexpected exception of an unknown type\n");
    std::abort();
  }
}

/// A property the code under test promises did not hold: say which and abort.
[[noreturn]] inline void violated(const std::string& what) {
  std::fprintf(stderr, "fuzz: property violated: %s\n", what.c_str());
  std::abort();
}

}  // namespace hypark::fuzz
