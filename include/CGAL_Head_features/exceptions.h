// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_EXCEPTIONS_H
#define CGAL_HEAD_FEATURES_EXCEPTIONS_H

#include <stdexcept>
#include <string>

namespace CGAL_Head_features {

/// \ingroup HF_core
/// thrown for invalid input data or options (a non-triangle mesh, an option out of range).
/// Always-on: these checks are not compiled out in Release, unlike `CGAL_precondition`.
class Invalid_input : public std::invalid_argument {
public:
  using std::invalid_argument::invalid_argument;
};

/// \ingroup HF_core
/// thrown when a file cannot be read or written, or its content is malformed.
class Io_error : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_EXCEPTIONS_H
