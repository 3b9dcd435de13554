// Ctrl-C during a tetmesh run: the first SIGINT asks the library to stop (through the progress
// callback, which then returns false), so the run ends with Error{Cancelled} (exit 7) and no
// output files; a second SIGINT terminates at once, as usual.
#pragma once

namespace tetmesh::cli {

// Installs the SIGINT handler, unless the process was started with SIGINT ignored.
void catch_interrupts();
// True once a SIGINT has arrived.
bool interrupted();

}  // namespace tetmesh::cli
