# A project outside this tree that uses the installed package.
cmake_minimum_required(VERSION 3.16)
project(pss_consumer C CXX)
if (PSS_WITH_PARAVIEW)
  find_package(Python3 COMPONENTS Interpreter Development)
  find_package(ParaView REQUIRED COMPONENTS RemotingViews)
endif ()
find_package(PrefilteredScattering REQUIRED)
add_executable(pss-consumer main.cxx)
target_link_libraries(pss-consumer PRIVATE
  PSS::RenderingScattering PSS::FiltersScattering PSS::ScatteringCore)
if (TARGET PSS::IOOpenVDB)
  target_link_libraries(pss-consumer PRIVATE PSS::IOOpenVDB)
  target_compile_definitions(pss-consumer PRIVATE PSS_CONSUMER_OPENVDB)
endif ()
# Run from the build tree without installing: the installed libraries are in the prefix.
set_target_properties(pss-consumer PROPERTIES BUILD_RPATH "${CMAKE_PREFIX_PATH}/lib")
