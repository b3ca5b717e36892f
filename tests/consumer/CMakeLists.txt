# A program outside tillsim's tree that uses the installed package, as another project would:
#   cmake -S tests/consumer -B build-consumer -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-consumer
#   build-consumer/consumer scenarios/paper/default.yaml
cmake_minimum_required(VERSION 3.25)
project(tillsim_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(tillsim CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE tillsim::tillsim)
