# Fails if anything under stack/ includes a sim/ header, or if a stack target
# links aimbot_sim (read from the generated build files).
file(GLOB_RECURSE files ${SOURCE_DIR}/stack/*.hpp ${SOURCE_DIR}/stack/*.cpp ${SOURCE_DIR}/stack/*.h ${SOURCE_DIR}/stack/*.txt)
set(bad "")
foreach(f ${files})
  # Includes of sim headers or its libraries; in CMake files, aimbot_sim
  # outside comments.
  file(STRINGS ${f} lines REGEX "(#include[ \t]*[<\"](aimbot/sim/|sim/|embree|btBullet|sdf/))|^[^#]*aimbot_sim")
  if(lines)
    list(APPEND bad "${f}: ${lines}")
  endif()
endforeach()
file(GLOB_RECURSE link_files ${BINARY_DIR}/stack/*link.txt)
foreach(f ${link_files})
  file(READ ${f} content)
  if(content MATCHES "libaimbot_sim")
    list(APPEND bad "${f}: links aimbot_sim")
  endif()
endforeach()
if(bad)
  message(FATAL_ERROR "stack/ must not use sim/:\n${bad}")
endif()
list(LENGTH files n)
message(STATUS "layering ok: ${n} stack files checked")
