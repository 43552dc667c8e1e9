#pragma once
// Batch output names: mlslice's --output-name ({stem}, {ext}) and PrusaSlicer's
// output_filename_format ([key] or {key}: input_filename_base, input_filename,
// printer_model, and any setting of the run by its PrusaSlicer name, e.g. {layer_height}).
#include <string>
#include <utility>
#include <vector>

namespace mlslice {

using Settings = std::vector<std::pair<std::string, std::string>>;

// --output-name: {stem} the input's name without its extension, {ext} the format.
std::string expand_output_name(const std::string& pattern, const std::string& input, const std::string& format);

// --output-filename-format for `input` in `format` (cli, gcode, sl1 ...): placeholders
// replaced by `values` (key, value; keys with '_'), the name's extension (.gcode, .cli ...)
// replaced by the format's (appended if it has none), so one format serves every -f. Throws InputError
// naming an unknown placeholder (and the keys known), an unclosed one, or an expression
// ({if ...}) it does not evaluate.
std::string expand_output_filename_format(const std::string& format_text, const std::string& input,
                                          const std::string& format, const Settings& values);

}  // namespace mlslice
