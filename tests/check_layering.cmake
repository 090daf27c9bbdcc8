# The architecture's layering rules, checked on the sources (CMake script,
# run by CTest):
#  1. stack/ never includes sim/ or eval/ headers (nor Embree, Bullet,
#     libsdformat) and its CMake files never link aimbot_sim, aimbot_eval or
#     aimbot_tools: the robot program sees only the HAL;
#  2. the HAL core (hal/include, hal/src, hal/CMakeLists.txt; not the
#     backends under hal/replay) never includes io/ nor links aimbot_io: it
#     depends on nothing of ours;
#  3. eval/ never includes stack/ headers nor links aimbot_stack_*: the judge
#     shares no code with the judged.
# SOURCE_DIR is the tree to check. Each rule has a fixture tree with one
# violation under tests/fixtures/ (CTest expects the check to fail there).
set(bad "")

function(check_tree glob_root include_regex cmake_regex rule)
  file(GLOB_RECURSE files ${glob_root}/*.hpp ${glob_root}/*.cpp ${glob_root}/*.h)
  foreach(f ${files})
    file(STRINGS ${f} lines REGEX "#include[ \t]*[<\"](${include_regex})")
    if(lines)
      set(bad "${bad}\n${rule}: ${f}: ${lines}" PARENT_SCOPE)
      set(bad "${bad}\n${rule}: ${f}: ${lines}")
    endif()
  endforeach()
  file(GLOB_RECURSE cmakes ${glob_root}/CMakeLists.txt)
  foreach(f ${cmakes})
    # Lines that are not comments and name a forbidden target.
    file(STRINGS ${f} lines REGEX "^[^#]*(${cmake_regex})")
    if(lines)
      set(bad "${bad}\n${rule}: ${f}: ${lines}" PARENT_SCOPE)
      set(bad "${bad}\n${rule}: ${f}: ${lines}")
    endif()
  endforeach()
  list(LENGTH files n)
  message(STATUS "layering: ${rule}: ${n} files checked")
endfunction()

check_tree(${SOURCE_DIR}/stack "aimbot/sim/|sim/|aimbot/eval/|embree|btBullet|sdf/"
           "aimbot_sim|aimbot_eval|aimbot_tools" "stack never uses sim or eval")
# The HAL core: everything under hal/ except the backends' folders.
file(GLOB hal_core_dirs LIST_DIRECTORIES true ${SOURCE_DIR}/hal/include ${SOURCE_DIR}/hal/src)
foreach(d ${hal_core_dirs})
  check_tree(${d} "aimbot/io/|aimbot/sim/|aimbot/stack/|aimbot/eval/" "aimbot_io" "hal core depends on nothing of ours")
endforeach()
if(EXISTS ${SOURCE_DIR}/hal/CMakeLists.txt)
  file(STRINGS ${SOURCE_DIR}/hal/CMakeLists.txt lines REGEX "^[^#]*(aimbot_io|aimbot_sim|aimbot_stack|aimbot_eval)")
  if(lines)
    set(bad "${bad}\nhal core depends on nothing of ours: ${SOURCE_DIR}/hal/CMakeLists.txt: ${lines}")
  endif()
endif()
check_tree(${SOURCE_DIR}/eval "aimbot/stack/" "aimbot_stack_" "eval never uses stack")

if(bad)
  message(FATAL_ERROR "layering violated:${bad}")
endif()
message(STATUS "layering ok")
