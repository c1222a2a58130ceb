# The OpenCV modules the project uses (core, imgproc, imgcodecs, videoio), from Debian's split
# packages libopencv-{core,imgproc,imgcodecs,videoio}-dev (scripts/install-deps.sh). Their
# OpenCVConfig.cmake lives only in libopencv-dev, which installs every OpenCV module and 114
# packages more (88 MB: Qt, VTK, Open MPI) for nothing, so the modules are found here by their
# files.
#
# Gives VsssOpenCV::OpenCV, with the include folder (/usr/include/opencv4: off the default search
# path, so no header reaches OpenCV without linking it) and the four libraries.
set(_vsss_opencv_modules core imgproc imgcodecs videoio)

find_path(VsssOpenCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)
set(_vsss_opencv_required VsssOpenCV_INCLUDE_DIR)
foreach(m ${_vsss_opencv_modules})
  find_library(VsssOpenCV_${m}_LIBRARY opencv_${m})
  list(APPEND _vsss_opencv_required VsssOpenCV_${m}_LIBRARY)
endforeach()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(VsssOpenCV REQUIRED_VARS ${_vsss_opencv_required}
  REASON_FAILURE_MESSAGE "scripts/install-deps.sh installs the libopencv-MODULE-dev packages")

if(VsssOpenCV_FOUND AND NOT TARGET VsssOpenCV::OpenCV)
  add_library(VsssOpenCV::OpenCV INTERFACE IMPORTED)
  target_include_directories(VsssOpenCV::OpenCV INTERFACE ${VsssOpenCV_INCLUDE_DIR})
  foreach(m ${_vsss_opencv_modules})
    target_link_libraries(VsssOpenCV::OpenCV INTERFACE ${VsssOpenCV_${m}_LIBRARY})
  endforeach()
endif()
mark_as_advanced(VsssOpenCV_INCLUDE_DIR)
