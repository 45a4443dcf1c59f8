# FindGmsh: Debian's libgmsh-dev ships no CMake configuration, so locate the C++ API
# header and library by hand and expose them as the imported target gmsh::gmsh.
find_path(GMSH_INCLUDE_DIR NAMES gmsh.h)
find_library(GMSH_LIBRARY NAMES gmsh)

if(GMSH_INCLUDE_DIR AND EXISTS "${GMSH_INCLUDE_DIR}/gmsh.h")
  file(STRINGS "${GMSH_INCLUDE_DIR}/gmsh.h" _gmsh_version_lines REGEX "#define GMSH_API_VERSION \"")
  string(REGEX REPLACE ".*\"([0-9.]+)\".*" "\\1" GMSH_VERSION "${_gmsh_version_lines}")
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Gmsh
  REQUIRED_VARS GMSH_LIBRARY GMSH_INCLUDE_DIR
  VERSION_VAR GMSH_VERSION)

if(Gmsh_FOUND AND NOT TARGET gmsh::gmsh)
  add_library(gmsh::gmsh UNKNOWN IMPORTED)
  set_target_properties(gmsh::gmsh PROPERTIES
    IMPORTED_LOCATION "${GMSH_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${GMSH_INCLUDE_DIR}")
endif()
mark_as_advanced(GMSH_INCLUDE_DIR GMSH_LIBRARY)
