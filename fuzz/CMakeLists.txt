# libFuzzer targets of spacewalk. Configure a separate build folder with clang:
#   cmake -S . -B build-asan -DSPACEWALK_FUZZ=ON -DSPACEWALK_SANITIZE=ON \
#         -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14 -DSPACEWALK_BUILD_GUI=OFF
#   cmake --build build-asan -j2 --target fuzz_all
#   ./dev fuzz 30          # every target for 30 s, regressions replayed first
# (./dev sanitize and ./dev fuzz share that one clang build: the test suite runs under ASan +
# UBSan and the fuzzers link the same instrumented library.)
# The spacewalk libraries themselves are compiled with coverage instrumentation
# (-fsanitize=fuzzer-no-link) plus ASan and UBSan so that findings inside io/ and mesh/ are
# caught where they happen. Seed corpora are assembled at configure time from tests/ and,
# when SPACEWALK_SHARED_DATA names a folder of outside meshes, from there too (copied into the
# build folder, never committed here).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SPACEWALK_FUZZ needs clang (libFuzzer): configure with "
                      "-DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14")
endif()

# With SPACEWALK_SANITIZE=ON (one build for `./dev sanitize` and `./dev fuzz`) the top level
# already adds ASan + UBSan to everything; otherwise only the library and the targets get them.
if(SPACEWALK_SANITIZE)
  set(SW_FUZZ_SANITIZE)
else()
  set(SW_FUZZ_SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined
                       -fno-omit-frame-pointer)
  target_link_options(spacewalk INTERFACE -fsanitize=address,undefined)
endif()
# Every geometry layer (src/CMakeLists.txt) and the umbrella library that joins them.
foreach(lib ${SPACEWALK_EXPORTED_TARGETS})
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${SW_FUZZ_SANITIZE})
endforeach()

# name -> seed selection. Each target gets the files whose name matches SEED_NAME_<t> or
# whose first 4 KB match SEED_HEAD_<t> (content, for extension-less Geomview files).
set(SW_FUZZ_TARGETS off gv_mesh skel vect list obj ply medit swc stl build trace pgm nrrd vtk vtk_mesh
                    vtu msh tetgen)
set(SEED_NAME_off "\\.off$")
set(SEED_HEAD_off "(^|\n)[ \t]*(ST)?C?N?4?n?OFF")
set(SEED_NAME_gv_mesh "^$")
set(SEED_HEAD_gv_mesh "(^|\n)[ \t]*[UVCNZ4u]*v?n?MESH")
set(SEED_NAME_skel "\\.skel$")
set(SEED_HEAD_skel "(^|\n)[ \t]*4?n?SKEL")
set(SEED_NAME_vect "\\.vect$")
set(SEED_HEAD_vect "(^|\n)[ \t]*4?n?VECT")
set(SEED_NAME_list "\\.list$")
set(SEED_HEAD_list "(^|\n)[ \t]*(LIST|\\{)")
set(SEED_NAME_obj "\\.obj$")
set(SEED_HEAD_obj "^$")
set(SEED_NAME_ply "\\.ply$")
set(SEED_HEAD_ply "^ply")
set(SEED_NAME_medit "^$")
set(SEED_HEAD_medit "MeshVersionFormatted")
set(SEED_NAME_swc "\\.swc$")
set(SEED_HEAD_swc "^SPACEWALK")
set(SEED_NAME_stl "\\.stl$")
set(SEED_HEAD_stl "^solid")
set(SEED_NAME_build "^$")
set(SEED_HEAD_build "^$")
set(SEED_NAME_trace "^$")
set(SEED_HEAD_trace "^$")
set(SEED_NAME_pgm "\\.(pgm|png)$")
set(SEED_HEAD_pgm "^P[25]")
set(SEED_NAME_nrrd "\\.nrrd$")
set(SEED_HEAD_nrrd "^NRRD000")
set(SEED_NAME_vtk "\\.vtk$")
set(SEED_HEAD_vtk "^# vtk DataFile")
set(SEED_NAME_vtk_mesh "\\.vtk$")
set(SEED_HEAD_vtk_mesh "^# vtk DataFile")
set(SEED_NAME_vtu "\\.vt[up]$")
set(SEED_HEAD_vtu "<VTKFile")
set(SEED_NAME_msh "\\.msh$")
set(SEED_HEAD_msh "^\\$MeshFormat")
# TetGen inputs are several files joined by NUL bytes: only the committed seeds.
set(SEED_NAME_tetgen "^$")
set(SEED_HEAD_tetgen "^$")

# Candidate seed files: the project's test inputs (real meshes among them), the hostile
# corpus, our own small seeds, and the files of SPACEWALK_SHARED_DATA (when given).
set(_globs ${PROJECT_SOURCE_DIR}/tests/data/* ${PROJECT_SOURCE_DIR}/tests/hostile/*)
if(SPACEWALK_SHARED_DATA)
  list(APPEND _globs ${SPACEWALK_SHARED_DATA}/*)
endif()
file(GLOB_RECURSE _cands ${_globs})
list(FILTER _cands EXCLUDE REGEX "(README|EXPECTATIONS|COPYING)[^/]*$|\\.txt$|\\.json$|\\.md$")

set(SW_FUZZ_CORPUS ${CMAKE_CURRENT_BINARY_DIR}/corpus)
set(_all_fuzzers)
foreach(t ${SW_FUZZ_TARGETS})
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_link_libraries(fuzz_${t} PRIVATE spacewalk)
  target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer ${SW_FUZZ_SANITIZE})
  target_compile_definitions(fuzz_${t} PRIVATE SW_FUZZ_ABORT=1)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(fuzz_${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  list(APPEND _all_fuzzers fuzz_${t})

  # Seeds: committed hand-made ones, then matching project and shared files (re-copied at
  # every configure; the fuzzer's own finds go to corpus/<t>/work, which is kept).
  set(_seed_dir ${SW_FUZZ_CORPUS}/${t}/seeds)
  file(REMOVE_RECURSE ${_seed_dir})
  file(MAKE_DIRECTORY ${_seed_dir} ${SW_FUZZ_CORPUS}/${t}/work)
  file(GLOB _own ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${t}/*)
  if(_own)
    file(COPY ${_own} DESTINATION ${_seed_dir})
  endif()
  foreach(f ${_cands})
    get_filename_component(_fname ${f} NAME)
    set(_take FALSE)
    if(_fname MATCHES "${SEED_NAME_${t}}")
      set(_take TRUE)
    else()
      file(READ ${f} _head LIMIT 4096)
      if(_head MATCHES "${SEED_HEAD_${t}}")
        set(_take TRUE)
      endif()
    endif()
    if(_take)
      # Flatten the path into a unique name (same base names occur in several folders).
      file(RELATIVE_PATH _rel ${PROJECT_SOURCE_DIR}/.. ${f})
      string(REGEX REPLACE "[^A-Za-z0-9._-]" "_" _flat "${_rel}")
      configure_file(${f} ${_seed_dir}/${_flat} COPYONLY)
    endif()
  endforeach()
  file(GLOB _n ${_seed_dir}/*)
  list(LENGTH _n _count)
  message(STATUS "fuzz_${t}: ${_count} seed files")

  # CTest: replay the committed regression inputs of this target (each must pass).
  file(GLOB _reg ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t}/*)
  if(_reg)
    add_test(NAME fuzz_${t}_regressions COMMAND fuzz_${t} ${_reg})
  endif()
endforeach()
enable_testing()
add_custom_target(fuzz_all DEPENDS ${_all_fuzzers})
