# Static programs. tetmesh, tetcheck and tetdiff are linked with -static unless
# TETMESH_STATIC_PROGRAMS is OFF: a dynamically linked tetmesh spends about 5 ms of every run in
# the dynamic loader (symbol relocations against libstdc++, GMP and MPFR), more than meshing a
# small PLC takes, and it maps 1.5 MiB more (docs/benchmarks.md). Libraries, tests and the
# Python module stay dynamic. Sanitizer builds cannot link statically, so they never do, nor
# can programs linking a shared libtetmesh (BUILD_SHARED_LIBS).
option(TETMESH_STATIC_PROGRAMS "Link the tetmesh, tetcheck and tetdiff programs statically" ON)
set(TETMESH_LINK_STATIC ${TETMESH_STATIC_PROGRAMS})
if(TETMESH_SANITIZE OR TETMESH_TSAN OR TETMESH_FUZZ OR CMAKE_CXX_FLAGS MATCHES "sanitize" OR
   BUILD_SHARED_LIBS)
  set(TETMESH_LINK_STATIC OFF)
endif()

# Lets programs marked static link the archive (libgmp.a) where `target`, an interface target
# such as CGAL::CGAL, names a shared library (libgmp.so) that has one beside it.
function(tetmesh_static_alternatives target)
  get_target_property(aliased ${target} ALIASED_TARGET)  # CGAL::CGAL is an alias of CGAL
  if(aliased)
    set(target ${aliased})
  endif()
  get_target_property(libs ${target} INTERFACE_LINK_LIBRARIES)
  set(choices)
  foreach(lib IN LISTS libs)
    set(archive "")
    if(lib MATCHES "^(.*)\\.so$")
      set(archive "${CMAKE_MATCH_1}.a")
    endif()
    if(archive AND EXISTS "${archive}")
      list(APPEND choices "$<IF:$<BOOL:$<TARGET_PROPERTY:TETMESH_STATIC_LINK>>,${archive},${lib}>")
    else()
      list(APPEND choices "${lib}")
    endif()
  endforeach()
  set_target_properties(${target} PROPERTIES INTERFACE_LINK_LIBRARIES "${choices}")
endfunction()

function(tetmesh_static_program target)
  if(TETMESH_LINK_STATIC)
    set_target_properties(${target} PROPERTIES TETMESH_STATIC_LINK ON)
    target_link_options(${target} PRIVATE -static)
  endif()
endfunction()
