# A fracture code's view of the installed package: nothing but find_package.
cmake_minimum_required(VERSION 3.16)
project(suspension_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(suspension 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE suspension::closure)
target_compile_options(consumer PRIVATE -Wall -Wextra -Wpedantic)
