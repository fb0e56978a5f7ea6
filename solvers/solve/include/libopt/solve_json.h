#pragma once
// Guesses and results as JSON text and back (checkpoints, reproducible
// runs, warm starts across processes). Every field round-trips: matrices
// are arrays of rows, NaN is written as null and read back as NaN, doubles
// with 17 significant digits (a result read back equals the one written).
#include <string>

#include "libopt/guess.h"
#include "libopt/solve.h"

namespace libopt {

std::string to_json(const Guess& guess);
std::string to_json(const SolveResult& result);
// Throw std::invalid_argument naming the field when the text is not valid.
Guess guess_from_json(const std::string& text);
SolveResult result_from_json(const std::string& text);

}  // namespace libopt
