# cmake -Dwant=V -DCMAKE_PREFIX_PATH=P -P version_check.cmake: prints "found" or "refused".
# Only the version file runs when it refuses (the config itself needs a language for Threads).
find_package(tetmesh ${want} CONFIG QUIET)
if(tetmesh_FOUND)
  message("found")
else()
  message("refused")
endif()
