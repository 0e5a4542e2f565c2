# SPDX-License-Identifier: GPL-3.0-or-later
# Run by `cmake --install` before anything is copied: the install prefix (under DESTDIR,
# when set) must be a directory this user may create and write; else one message that
# says which path, why, and what to do, and nothing is installed.
set(mgm_prefix "$ENV{DESTDIR}${CMAKE_INSTALL_PREFIX}")
set(mgm_probe "${mgm_prefix}/.mgm-install-probe")
execute_process(COMMAND "${CMAKE_COMMAND}" -E make_directory "${mgm_prefix}"
  RESULT_VARIABLE mgm_made ERROR_VARIABLE mgm_why OUTPUT_QUIET)
if (mgm_made EQUAL 0)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E touch "${mgm_probe}"
    RESULT_VARIABLE mgm_made ERROR_VARIABLE mgm_why OUTPUT_QUIET)
  file(REMOVE "${mgm_probe}")
endif ()
if (NOT mgm_made EQUAL 0)
  string(STRIP "${mgm_why}" mgm_why)
  message(FATAL_ERROR
    "MGM: cannot install to '${mgm_prefix}': this user cannot create or write that directory"
    " (${mgm_why}). Nothing was installed. Choose a prefix you can write, e.g."
    " `cmake --install build --prefix $HOME/.local`, or run the install as a user who may"
    " write there.")
endif ()
