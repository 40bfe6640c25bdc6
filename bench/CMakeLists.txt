add_executable(bench_forces bench_forces.cpp)
target_link_libraries(bench_forces PRIVATE shoal_core)
target_compile_options(bench_forces PRIVATE ${SHOAL_WARNINGS})
