// mlslice: slices point clouds on their MLS surface. This file dispatches the commands
// and owns the exit codes: 0 success, 1 bad input or usage, 2 internal error, 3 a topology
// check failed (`slice --strict`, `analyze`); SIGINT/SIGTERM: temporaries removed, then the process
// ends by that signal (a shell sees 128 + signal: 130, 143).
#include <boost/program_options.hpp>
#include <csignal>
#include <iostream>

#include "apps/command_line.hpp"
#include "apps/commands.hpp"
#include "apps/profile.hpp"
#include "core/input_error.hpp"
#include "io/atomic_file.hpp"

namespace mlslice {

namespace po = boost::program_options;

bool parse_command(const Args& args, const std::string& usage, const std::string& about,
                   po::options_description& options, const po::positional_options_description& positional,
                   po::variables_map& vm, LoadedProfile* profile) {
  options.add_options()("help,h", "show this help");
  po::store(po::command_line_parser(args).options(options).positional(positional).run(), vm);
  // Profiles: a value already stored wins, so the command line first, then the last file.
  if (options.find_nothrow("load", false) && vm.count("load")) {
    const auto files = vm["load"].as<std::vector<std::string>>();
    LoadedProfile unused;
    for (auto f = files.rbegin(); f != files.rend(); ++f)
      po::store(po::command_line_parser(profile_tokens(*f, options, profile ? *profile : unused)).options(options).run(),
                vm);
  }
  if (vm.count("help")) {
    std::cout << "usage: " << usage << "\n\n" << about << "\n\n" << options << "\n";
    return false;
  }
  po::notify(vm);
  return true;
}

namespace {

const char* kOverview =
    "usage: mlslice <command> [options]\n"
    "\n"
    "Slices scanned point clouds on their moving-least-squares surface.\n"
    "\n"
    "commands:\n"
    "  info FILE      validate a point cloud and report its MLS parameters\n"
    "  analyze FILE   critical points, Morse-Smale complex and Reeb graph (JSON, PLY)\n"
    "  slice FILE     layers as CLI, SLC and SVG, checked against the Reeb graph\n"
    "  inspect FILE   layers, contours and bounding box of a CLI or SLC file\n"
    "  sample SHAPE   write a point cloud sampled on an analytic surface\n"
    "  bench          measure MLS evaluation and neighbour-search speed\n"
    "\n"
    "  mlslice <command> --help   options of one command\n"
    "  mlslice --version          print the version\n"
    "\n"
    "exit status: 0 done, 1 bad input or usage, 2 internal error, 3 topology check failed\n";

int dispatch(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << kOverview;
    return 1;
  }
  const std::string command = argv[1];
  const Args args(argv + 2, argv + argc);
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << kOverview;
    return 0;
  }
  if (command == "--version") {
    std::cout << "mlslice " << MLSLICE_VERSION << "\n";
    return 0;
  }
  if (command == "info") return run_info(args);
  if (command == "analyze") return run_analyze(args);
  if (command == "slice") return run_slice(args);
  if (command == "inspect") return run_inspect(args);
  if (command == "sample") return run_sample(args);
  if (command == "bench") return run_bench(args);
  throw po::error("unknown command '" + command +
                  "', expected info, analyze, slice, inspect, sample or bench (see mlslice --help)");
}

}  // namespace
}  // namespace mlslice

namespace {
// SIGINT / SIGTERM: remove the temporaries of the outputs being written, then exit
// 128 + signal as a shell expects (no partial file is left: finished outputs were renamed
// into place, unfinished ones are gone).
extern "C" void on_signal(int sig) {
  mlslice::remove_temporaries();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}
}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    return mlslice::dispatch(argc, argv);
  } catch (const mlslice::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  } catch (const boost::program_options::error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "error: internal error: " << e.what() << "\n";
    return 2;
  }
}
