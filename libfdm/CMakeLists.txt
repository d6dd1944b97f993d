# The flight dynamics model: parse (Expat), model (properties, functions, environment,
# vehicle), sim (state, step, integrators, scripts, output). Knows nothing of campaigns.
find_package(EXPAT REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
# SUNDIALS CVODE: the adaptive integrator (value 11), private to the library.
find_package(SUNDIALS REQUIRED CONFIG)

file(GLOB SORTIE_FDM_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/parse/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp)
add_library(sortie_fdm STATIC ${SORTIE_FDM_SOURCES})
target_include_directories(sortie_fdm PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sortie_fdm PRIVATE EXPAT::EXPAT SUNDIALS::cvode SUNDIALS::nvecserial
                      PUBLIC Eigen3::Eigen)
