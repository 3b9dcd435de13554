// tetmesh — command-line front end. Resolves file names, reads, calls the library, writes,
// prints. Every failure becomes "tetmesh: error: ..." on stderr and a non-zero exit code.
#include <chrono>
#include <functional>
#include <cstdio>
#include <exception>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/file_naming.h"
#include "cli/help_text.h"
#include "cli/interrupt.h"
#include "cli/name_the_input.h"
#include "cli/progress_line.h"
#include "cli/read_input.h"
#include "cli/verify_output.h"
#include "cli/write_intersections.h"
#include "cli/write_output.h"
#include "tetmesh/error.h"
#include "tetmesh/options.h"
#include "tetmesh/tetrahedralize.h"

namespace {

using namespace tetmesh;

// Writes the outputs one by one; a Ctrl-C in between removes those already written and ends
// the run as cancelled, so an interrupted run leaves no partial set of files.
void write_or_cancel(const std::vector<cli::OutputFile>& outputs, const Options& options,
                     const MeshData& out, const std::string& command_line,
                     const std::function<void(const std::string&)>& say) {
  std::vector<std::string> written;
  for (const cli::OutputFile& file : outputs) {
    if (cli::interrupted()) {
      for (const std::string& path : written) std::remove(path.c_str());
      throw Error(ErrorKind::Cancelled, "interrupted while writing; the files written so far "
                                        "were removed");
    }
    cli::write_outputs({file}, options, out, command_line, say);
    written.push_back(file.path);
  }
}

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
  cli::ProgressLine progress_line(!options.quiet);
  auto say = [&](const std::string& line) {
    if (options.quiet) return;
    progress_line.clear();
    std::cout << line << std::endl;  // flushed: whoever reads a pipe sees the phase under way
  };
  cli::InputFiles files = cli::resolve_files(inputs[0], options);
  say("Opening " + files.main_path + ".");
  MeshData in = cli::read_input(files, options);

  LogSink log;
  if (!options.quiet)
    log = [&](std::string_view line) {
      progress_line.clear();
      std::cout << line << std::endl;
    };
  cli::catch_interrupts();
  const ProgressCallback progress = [&](std::string_view phase, double fraction) {
    progress_line.update(phase, fraction);
    return !cli::interrupted();
  };
  MeshData out;
  try {
    out = tetrahedralize(options, in, log, progress);
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::Cancelled && cli::interrupted())
      throw Error(ErrorKind::Cancelled, std::string("interrupted; no files written (") + e.what() +
                                            ")");
    throw cli::name_the_input(e, files.main_path);
  }
  progress_line.clear();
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
  write_or_cancel(outputs, options, out, command_line, say);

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
