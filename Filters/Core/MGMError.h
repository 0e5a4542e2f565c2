// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMError.h
 * @brief The exception the core layer throws on bad input.
 *
 * The message says what is wrong, where, and what to do; the VTK wrappers turn it into
 * vtkErrorMacro and an empty output, so nothing crashes and nothing is half-written.
 */
#ifndef MGMError_h
#define MGMError_h

#include <stdexcept>
#include <string>

namespace mgm
{
/// Loops shorter than this run on one thread: a parallel region costs more than it saves,
/// and idle threads that spin slow down other processes.
constexpr long long ParallelThreshold = 20000;

class Error : public std::runtime_error
{
public:
  explicit Error(const std::string& message)
    : std::runtime_error(message)
  {
  }
};
} // namespace mgm

#endif
