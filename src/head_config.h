// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_SRC_HEAD_CONFIG_H
#define CGAL_HEAD_FEATURES_SRC_HEAD_CONFIG_H

// The per-area feature configuration as text: a strict JSON file
//   {"areas": {"eyes": {"method": "mls", "quantity": "kmax", "truncate": 0, "threshold": "average",
//                       "ops": "close:1", "params": {"rings": 3}}, "lips": {...}}}
// and the command-line override "eyes:method=jet,quantity=kmax,threshold=percentile:80,ops=open:1".
// An area that is not mentioned keeps its recipe; a recipe whose method changes loses the old
// method's parameters (they rarely mean anything to another estimator).

#include <CGAL_Head_features/head/area_features.h>

#include <filesystem>
#include <string>

namespace CGAL_Head_features {

/// parses a threshold rule: "average", "below_average", "at_least:A", "at_most:B", "interval:A:B",
/// "percentile:P" or "percentile:P:Q", "z_score:Z" or "z_score:Z1:Z2" ("z-score" is accepted too);
/// throws `Invalid_input` quoting the text.
Threshold parse_threshold_rule(const std::string& text);

/// the rule of `threshold` in the syntax of `parse_threshold_rule()`, exact to the last bit.
std::string threshold_rule_text(const Threshold& threshold);

/// applies the JSON document `text` on top of `base`; throws `Invalid_input` naming an unknown key,
/// a value of the wrong type, an unknown estimator, quantity, threshold or morphology step.
Area_feature_configuration parse_area_feature_config(const std::string& text,
                                                     const Area_feature_configuration& base = {});

/// reads the JSON file `path` on top of `base`; throws `Io_error` when it cannot be read and
/// `Invalid_input` "<path>: <reason>" when its content is wrong.
Area_feature_configuration read_area_feature_config(const std::filesystem::path& path,
                                                    const Area_feature_configuration& base = {});

/// applies one override "AREA:key=value,key=value,..." with keys method, quantity, truncate,
/// threshold, ops and param.NAME (an estimator parameter); a comma-separated item without '='
/// continues the previous value, so "ops=close:1,open:1" is one value. Throws `Invalid_input`.
void apply_area_feature_override(Area_feature_configuration& configuration, const std::string& text);

/// the recipe as a JSON object in the configuration syntax.
std::string area_feature_recipe_json(const Area_feature_recipe& recipe);

/// the whole configuration as a JSON document that `parse_area_feature_config()` reads back equal.
std::string area_feature_config_json(const Area_feature_configuration& configuration);

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_SRC_HEAD_CONFIG_H
