# The config-parser fuzz target (configure with CC=clang CXX=clang++ -DLUBDYN_FUZZ=ON).
add_executable(lubdyn_config_fuzzer config_fuzzer.cpp)
target_compile_options(lubdyn_config_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(lubdyn_config_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(lubdyn_config_fuzzer PRIVATE lubdyn_core)
