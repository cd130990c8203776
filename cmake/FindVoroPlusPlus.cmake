# Finds voro++ (3D Voronoi and radical tessellations). Debian's voro++-dev
# ships neither a CMake package nor a pkg-config file, and puts the headers
# in include/voro++/, which upstream's own examples add to the include path
# (#include "voro++.hh"); PATH_SUFFIXES finds either layout.
find_path(VoroPlusPlus_INCLUDE_DIR voro++.hh PATH_SUFFIXES voro++)
find_library(VoroPlusPlus_LIBRARY NAMES voro++)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(VoroPlusPlus
  REQUIRED_VARS VoroPlusPlus_LIBRARY VoroPlusPlus_INCLUDE_DIR
  FAIL_MESSAGE "voro++ not found: apt-get install voro++-dev")
if(VoroPlusPlus_FOUND AND NOT TARGET VoroPlusPlus::voro++)
  add_library(VoroPlusPlus::voro++ UNKNOWN IMPORTED)
  set_target_properties(VoroPlusPlus::voro++ PROPERTIES
    IMPORTED_LOCATION "${VoroPlusPlus_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${VoroPlusPlus_INCLUDE_DIR}")
endif()
