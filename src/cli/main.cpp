// tetmesh — command-line front end. Resolves file names, reads, calls the library, writes,
// prints. Every failure becomes "tetmesh: error: ..." on stderr and a non-zero exit code.
#include <chrono>
#include <exception>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/file_naming.h"
#include "cli/help_text.h"
#include "cli/read_input.h"
#include "cli/verify_output.h"
#include "cli/write_intersections.h"
#include "cli/write_output.h"
#include "tetmesh/error.h"
#include "tetmesh/options.h"
#include "tetmesh/tetrahedralize.h"

namespace {

using namespace tetmesh;

int run(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << cli::usage_text();
    return exit_code(ErrorKind::Usage);
  }
  std::string switches;
  std::vector<std::string> inputs;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (!arg.empty() && arg[0] == '-') switches += arg.substr(1);
    else inputs.push_back(arg);
  }
  Options options = parse_switches(switches);
  if (options.help) {
    std::cout << cli::help_text();
    return 0;
  }
  if (options.version) {
    std::cout << cli::version_text();
    return 0;
  }
  if (inputs.empty()) throw Error(ErrorKind::Usage, "no input file given (see tetmesh -h)");
  if (inputs.size() > 1)
    throw Error(ErrorKind::Usage, "more than one input file given: " + inputs[0] + ", " + inputs[1]);

  const auto start = std::chrono::steady_clock::now();
  auto say = [&](const std::string& line) {
    if (!options.quiet) std::cout << line << '\n';
  };
  cli::InputFiles files = cli::resolve_files(inputs[0], options);
  say("Opening " + files.main_path + ".");
  MeshData in = cli::read_input(files, options);

  LogSink log;
  if (!options.quiet) log = [](std::string_view line) { std::cout << line << '\n'; };
  MeshData out = tetrahedralize(options, in, log);
  std::string command_line = "-" + switches + " " + inputs[0];
  if (switches.empty()) command_line = inputs[0];
  if (options.detect_intersections) {
    cli::write_intersections(files, options, out, command_line, say);
    return 0;
  }
  if (options.check > 0) {
    std::ostringstream report;
    const bool passed = cli::verify_output(options, in, out, report);
    if (!options.quiet || !passed) (passed ? std::cout : std::cerr) << report.str();
    if (!passed) {
      std::cerr << "tetmesh: error: the mesh failed verification; no files written\n";
      return kExitVerificationFailed;
    }
  }

  auto outputs = cli::planned_outputs(files, options, out);
  cli::check_no_overwrite(files, outputs);
  cli::write_outputs(outputs, options, out, command_line, say);

  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  say("");
  say("Total running seconds:  " + std::to_string(seconds));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const tetmesh::Error& e) {
    std::cerr << "tetmesh: error: " << e.what() << '\n';
    return tetmesh::exit_code(e.kind());
  } catch (const std::bad_alloc&) {
    std::cerr << "tetmesh: error: out of memory\n";
    return tetmesh::exit_code(tetmesh::ErrorKind::Internal);
  } catch (const std::exception& e) {
    std::cerr << "tetmesh: internal error: " << e.what() << '\n';
    return tetmesh::exit_code(tetmesh::ErrorKind::Internal);
  }
}
