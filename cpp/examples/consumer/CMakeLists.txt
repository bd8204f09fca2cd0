# A program that uses the installed anmpc C++ package, as a user's project would.
cmake_minimum_required(VERSION 3.21)
project(anmpc_consumer LANGUAGES CXX)
find_package(anmpc 0.2 CONFIG REQUIRED)
add_executable(paper_loop main.cpp)
target_link_libraries(paper_loop PRIVATE anmpc::core)
# A 1 kHz loop hosting the controller through its lifecycle.
find_package(Threads REQUIRED)
add_executable(hosting_loop hosting_loop.cpp)
target_link_libraries(hosting_loop PRIVATE anmpc::core Threads::Threads)
# A 1 kHz loop hosting the 7-joint chain on the simulated Panda.
add_executable(panda_loop panda_loop.cpp)
target_link_libraries(panda_loop PRIVATE anmpc::core Threads::Threads)
