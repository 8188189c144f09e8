// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#include "mesh_template_instances.h"

namespace CGAL_Head_features {
CGAL_HEAD_FEATURES_MESH_TEMPLATE_INSTANCES(template)
} // namespace CGAL_Head_features
