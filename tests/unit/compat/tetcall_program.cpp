// The manual's example program tetcall.cxx (TetGen 1.4 manual, section 5.5), as typed in
// tests/install/compat_consumer/tetcall.cxx for the installed tetmesh::compat, compiled here
// with its main renamed: code written for TetGen compiles unchanged against our "tetgen.h".
// Called by tetcall_test.cpp.
#pragma GCC diagnostic ignored "-Wunused-parameter"  // the manual's main ignores argc, argv
#define main tetcall_main
#include "install/compat_consumer/tetcall.cxx"
