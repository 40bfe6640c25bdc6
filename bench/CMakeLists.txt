add_executable(bench_forces bench_forces.cpp)
target_link_libraries(bench_forces PRIVATE shoal_core)
target_compile_options(bench_forces PRIVATE ${SHOAL_WARNINGS})

# The same solver with the density-diffusion code removed by the preprocessor (a separate build of the
# sources, so that nothing of the term exists in it): bench/ddt_off.sh compares it with DensityDT=none.
add_library(shoal_core_without_ddt STATIC EXCLUDE_FROM_ALL ${SHOAL_CORE_SOURCES}
            ${CMAKE_SOURCE_DIR}/src/backends/cuda/no_cuda.cpp)
target_include_directories(shoal_core_without_ddt PUBLIC ${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(shoal_core_without_ddt PUBLIC Eigen3::Eigen tinyxml2::tinyxml2 OpenMP::OpenMP_CXX ${HDF5_C_LIBRARIES})
target_include_directories(shoal_core_without_ddt PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(shoal_core_without_ddt PUBLIC SHOAL_NO_DENSITY_DIFFUSION_CODE)
target_compile_options(shoal_core_without_ddt PRIVATE ${SHOAL_WARNINGS} PUBLIC ${SHOAL_ARCH_OPTIONS})
add_executable(bench_forces_without_ddt_code EXCLUDE_FROM_ALL bench_forces.cpp)
target_link_libraries(bench_forces_without_ddt_code PRIVATE shoal_core_without_ddt)

if(SHOAL_CUDA)
  add_executable(bench_cuda bench_cuda.cpp)
  target_link_libraries(bench_cuda PRIVATE shoal_core)
  target_compile_options(bench_cuda PRIVATE ${SHOAL_WARNINGS})
  add_executable(gpu_ceilings gpu_ceilings.cu)
  target_compile_options(gpu_ceilings PRIVATE ${SHOAL_WARNINGS})
endif()
