#include "cli/name_the_input.h"

#include <filesystem>

namespace tetmesh::cli {

Error name_the_input(const Error& e, const std::string& input_path) {
  if (e.kind() != ErrorKind::Input && e.kind() != ErrorKind::Infeasible) return e;
  const std::string name = std::filesystem::path(input_path).filename().string();
  const std::string message = e.what();
  if (name.empty() || message.find(name) != std::string::npos) return e;
  return Error(e.kind(), input_path + ": " + message);
}

}  // namespace tetmesh::cli
