# The flight dynamics model: parse (Expat), model (properties, functions, environment,
# vehicle), sim (state, step, integrators, scripts, output). Knows nothing of campaigns.
find_package(EXPAT REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
# SUNDIALS CVODE: the adaptive integrator (value 11), private to the library. On by default
# (the test build needs it); the demo builds without it (libfdm/sim/cvode_none.cpp refuses
# integrator 11 at run time) so a fresh machine skips libsundials-dev's ~240 dependencies.
option(SORTIE_WITH_CVODE "Build the SUNDIALS CVODE integrator (value 11)" ON)
if(SORTIE_WITH_CVODE)
  find_package(SUNDIALS REQUIRED CONFIG)
endif()

file(GLOB SORTIE_FDM_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/parse/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp)
if(SORTIE_WITH_CVODE)
  list(REMOVE_ITEM SORTIE_FDM_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sim/cvode_none.cpp)
else()
  list(REMOVE_ITEM SORTIE_FDM_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sim/cvode.cpp)
endif()
add_library(sortie_fdm STATIC ${SORTIE_FDM_SOURCES})
target_include_directories(sortie_fdm PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sortie_fdm PRIVATE EXPAT::EXPAT PUBLIC Eigen3::Eigen)
if(SORTIE_WITH_CVODE)
  target_link_libraries(sortie_fdm PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial)
endif()
# The flight dynamics loop at -O3 in the RelWithDebInfo build too (as CMake's Release): 4% fewer
# instructions per c172x frame and 3-5% more frames per CPU-second than -O2 (bench_fdm c1723).
# Bit-identical results: no -ffast-math, and the baseline x86-64 target has no FMA to contract.
# Interprocedural optimization (-flto) was measured too: 9% more instructions and 7% slower.
target_compile_options(sortie_fdm PRIVATE $<$<CONFIG:RelWithDebInfo>:-O3>)
sortie_pch(sortie_fdm)
