#pragma once
// INI profiles (--load printer.ini --load material.ini): "key = value" lines, keys in
// PrusaSlicer's spelling (first_layer_height) or the command line's (first-layer-height),
// '#' and ';' comments, [section] headers ignored. Later files win over earlier ones, the
// command line over all of them.
#include <boost/program_options.hpp>
#include <string>
#include <vector>

namespace mlslice {

// The profile as command-line tokens for `options`. Throws InputError naming the file and
// line for an unreadable file, a line that is not key = value, or a key `options` lacks.
std::vector<std::string> profile_tokens(const std::string& path,
                                        const boost::program_options::options_description& options);

}  // namespace mlslice
