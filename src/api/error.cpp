#include "tetmesh/error.h"

namespace tetmesh {

const char* to_string(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::Usage: return "usage";
    case ErrorKind::Io: return "io";
    case ErrorKind::Input: return "input";
    case ErrorKind::Infeasible: return "infeasible";
    case ErrorKind::NotImplemented: return "not implemented";
    case ErrorKind::Cancelled: return "cancelled";
    case ErrorKind::Internal: return "internal";
  }
  return "unknown";
}

int exit_code(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::Usage: return 1;
    case ErrorKind::Io: return 2;
    case ErrorKind::Input: return 3;
    case ErrorKind::Infeasible: return 4;
    case ErrorKind::NotImplemented: return 5;
    case ErrorKind::Cancelled: return 7;
    case ErrorKind::Internal: return 70;
  }
  return 70;
}

}  // namespace tetmesh
