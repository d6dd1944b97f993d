file(GLOB SORTIE_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${SORTIE_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE sortie_fdm)
  target_compile_definitions(${name} PRIVATE SORTIE_REFERENCE_DIR="${SORTIE_REFERENCE_DIR}"
                                             SORTIE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()
