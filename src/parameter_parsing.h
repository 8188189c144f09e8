// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_SRC_PARAMETER_PARSING_H
#define CGAL_HEAD_FEATURES_SRC_PARAMETER_PARSING_H

#include <CGAL_Head_features/exceptions.h>

#include <map>
#include <set>
#include <string>

namespace CGAL_Head_features {

/// reads "key=value" estimator parameters into typed option fields; `finish()` throws
/// `Invalid_input` listing the accepted keys when an unknown key was given.
class Parameter_reader {
public:
  Parameter_reader(std::string owner, const std::map<std::string, std::string>& parameters)
    : owner_(std::move(owner)), parameters_(parameters) {}

  void read(const std::string& key, bool& value);
  void read(const std::string& key, double& value);
  void read(const std::string& key, unsigned& value);
  void finish() const;

private:
  const std::string* lookup(const std::string& key);
  [[noreturn]] void fail(const std::string& key, const std::string& text, const char* expected) const;

  std::string owner_;
  const std::map<std::string, std::string>& parameters_;
  std::set<std::string> known_;
};

/// parses "k1=v1,k2=v2" (or several "--param k=v") into a parameter list; throws `Invalid_input`.
std::map<std::string, std::string> parse_parameter_list(const std::string& text);

} // namespace CGAL_Head_features

#endif
