#pragma once
// Parsing of one command's arguments with Boost.Program_options, and --help.
#include <boost/program_options.hpp>
#include <string>

#include "apps/commands.hpp"
#include "apps/profile.hpp"

namespace mlslice {

// Parses args into vm, with the --load profiles if `options` has --load (what they hold
// beyond options goes into `profile`, when given). Returns false after printing the usage
// line and the options when --help is given. Throws boost::program_options::error on bad
// usage.
bool parse_command(const Args& args, const std::string& usage, const std::string& about,
                   boost::program_options::options_description& options,
                   const boost::program_options::positional_options_description& positional,
                   boost::program_options::variables_map& vm, LoadedProfile* profile = nullptr);

}  // namespace mlslice
