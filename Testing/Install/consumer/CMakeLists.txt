# SPDX-License-Identifier: GPL-3.0-or-later
# A project of a user's: MGM from its install, through find_package (Testing/Install/test_install.py).
cmake_minimum_required(VERSION 3.16)
project(MGMConsumer LANGUAGES C CXX)
find_package(MGM REQUIRED)
add_executable(mgm_consumer consumer.cxx)
target_link_libraries(mgm_consumer PRIVATE MGM::Filters)
