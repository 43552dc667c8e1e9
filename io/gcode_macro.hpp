#pragma once
// PrusaSlicer's G-code macro language, as its bundled printer profiles use it in their
// start and end G-code (PrusaSlicer 2.5): placeholders [key], {key}, {key[i]} and legacy
// [key_i]; expressions in braces with numbers, "strings", + - * / %, comparisons, =~ and
// !~ against /regular expressions/, and/or/not (&& || !), c ? a : b, min max int abs round;
// and blocks {if c}...{elsif c}...{else}...{endif}. Values are the configuration's keys as
// text ("215,210" is a list by extruder, "\"a\";\"b\"" a list of strings).
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace mlslice {

using MacroValues = std::vector<std::pair<std::string, std::string>>;

// The text with every placeholder, expression and block evaluated; the first of equal keys
// in `values` wins. Throws std::invalid_argument naming the line and what is wrong (an
// unknown key, an index past a list, a syntax error, an unbalanced {if}).
std::string expand_macros(const std::string& text, const MacroValues& values);

}  // namespace mlslice
