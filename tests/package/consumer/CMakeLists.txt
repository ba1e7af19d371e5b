# A program that uses an installed formsim, as a user's project would (docs/library.md).
# Built out of tree by tests/package/install_and_consume.cmake with
# -DCMAKE_PREFIX_PATH=<install prefix>.
cmake_minimum_required(VERSION 3.20)
project(formsim_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(formsim 0.1 REQUIRED)

add_executable(formsim_consumer main.cpp)
target_link_libraries(formsim_consumer PRIVATE formsim::sim formsim::scenario)
target_compile_options(formsim_consumer PRIVATE -Wall -Wextra -Wpedantic -Werror)

# A program with a control law of its own and the whole command line (formsim::cli).
add_executable(my_sim my_law.cpp)
target_link_libraries(my_sim PRIVATE formsim::cli)
target_compile_options(my_sim PRIVATE -Wall -Wextra -Wpedantic -Werror)
