#pragma once
// INI profiles (--load printer.ini --load material.ini): "key = value" lines, keys in
// PrusaSlicer's spelling (first_layer_height) or the command line's (first-layer-height),
// '#' and ';' comments, [section] headers ignored. Later files win over earlier ones, the
// command line over all of them. Any configuration PrusaSlicer writes loads: its keys that
// mlslice implements are used (per-extruder and normal/silent lists "a,b" take the first),
// the others are listed as ignored, never an error (nothing in a profile runs a program:
// post_process is one of the ignored). A key neither knows is an error with the closest
// known key.
#include <boost/program_options.hpp>
#include <string>
#include <utility>
#include <vector>

namespace mlslice {

// What the profiles held beyond the options they set.
struct LoadedProfile {
  // Every key = value as read (PrusaSlicer's names, '_'), the winning file's: for the
  // PrusaSlicer placeholders of start and end G-code.
  std::vector<std::pair<std::string, std::string>> values;
  // PrusaSlicer keys mlslice does not implement, each once.
  std::vector<std::string> ignored;
  // PrusaSlicer's start_gcode / end_gcode: the G-code itself (its "\n" escapes undone).
  std::string start_gcode, end_gcode;
  std::string start_gcode_from, end_gcode_from;  // the file each came from ("": none)
  // PrusaSlicer's per-layer templates: before_layer_gcode before each layer's Z move,
  // layer_gcode after it.
  std::string before_layer_gcode, layer_gcode;
  std::string before_layer_gcode_from, layer_gcode_from;
};

// The profile as command-line tokens for `options`; the rest goes into `loaded` (a key
// `loaded` already has keeps its value: files are read last first). Throws InputError
// naming the file and line for an unreadable file, a line that is not key = value, a key
// neither mlslice nor PrusaSlicer knows (with the closest known one), or a value mlslice
// cannot take (a percentage where it needs mm/s).
std::vector<std::string> profile_tokens(const std::string& path,
                                        const boost::program_options::options_description& options,
                                        LoadedProfile& loaded);

// Whether PrusaSlicer 2.5 has a configuration key of this name (apps/prusaslicer_keys.inc).
bool is_prusaslicer_key(const std::string& key);

}  // namespace mlslice
