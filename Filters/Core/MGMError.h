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
