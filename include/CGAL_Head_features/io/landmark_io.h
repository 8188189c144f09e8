// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_IO_LANDMARK_IO_H
#define CGAL_HEAD_FEATURES_IO_LANDMARK_IO_H

// Landmark files: JSON (the ground-truth format of ../shared/data and the pipeline's output),
// MeshLab picked points (.pp) and CSV.

#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/landmarks.h>
#include <CGAL_Head_features/io/json.h>

#include <cmath>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL_Head_features {

namespace internal {

inline std::string xml_escape(const std::string& s)
{
  std::string out;
  for(char c : s) {
    if(c == '&') out += "&amp;";
    else if(c == '<') out += "&lt;";
    else if(c == '>') out += "&gt;";
    else if(c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

} // namespace internal

/// \ingroup HF_io
/// writes `{"landmarks":[...],"missing":[...]` followed by `extra_members` (already formatted
/// JSON members such as `"frame":{...}`, each without a leading comma) and `}`.
inline void write_landmarks_json(std::ostream& os, const Landmark_set& set, const std::vector<std::string>& extra_members = {})
{
  using internal::json_escape;
  using internal::json_number;
  os << "{\n \"landmarks\": [";
  for(std::size_t i = 0; i < set.landmarks.size(); ++i) {
    const Landmark& l = set.landmarks[i];
    os << (i ? ",\n" : "\n") << "  {\"name\": \"" << json_escape(l.name) << "\", \"position\": [" << json_number(l.position.x())
       << ", " << json_number(l.position.y()) << ", " << json_number(l.position.z()) << "], \"vertex\": " << l.vertex
       << ", \"area\": \"" << json_escape(l.area) << "\", \"source\": \"" << json_escape(l.source)
       << "\", \"confidence\": " << json_number(l.confidence) << "}";
  }
  os << "\n ],\n \"missing\": [";
  for(std::size_t i = 0; i < set.missing.size(); ++i)
    os << (i ? ",\n" : "\n") << "  {\"name\": \"" << json_escape(set.missing[i].name) << "\", \"reason\": \""
       << json_escape(set.missing[i].reason) << "\"}";
  os << "\n ]";
  for(const auto& member : extra_members) os << ",\n " << member;
  os << "\n}\n";
}

/// \ingroup HF_io
/// writes the landmarks as a MeshLab picked-points file (.pp, the XML MeshLab's PickPoints tool reads).
inline void write_landmarks_pp(std::ostream& os, const Landmark_set& set, const std::string& mesh_file_name)
{
  os << "<!DOCTYPE PickedPoints>\n<PickedPoints>\n <DocumentData>\n  <DataFileName name=\""
     << internal::xml_escape(mesh_file_name) << "\"/>\n  <templateName name=\"\"/>\n </DocumentData>\n";
  for(const auto& l : set.landmarks)
    os << " <point x=\"" << internal::json_number(l.position.x()) << "\" y=\"" << internal::json_number(l.position.y())
       << "\" z=\"" << internal::json_number(l.position.z()) << "\" active=\"1\" name=\"" << internal::xml_escape(l.name)
       << "\"/>\n";
  os << "</PickedPoints>\n";
}

/// \ingroup HF_io
/// writes `name,x,y,z,vertex` lines under a header line.
inline void write_landmarks_csv(std::ostream& os, const Landmark_set& set)
{
  os << "name,x,y,z,vertex\n";
  for(const auto& l : set.landmarks)
    os << l.name << ',' << internal::json_number(l.position.x()) << ',' << internal::json_number(l.position.y()) << ','
       << internal::json_number(l.position.z()) << ',' << l.vertex << '\n';
}

/// \ingroup HF_io
/// reads the landmarks of a JSON document `{"landmarks":[{"name","position":[x,y,z],"vertex"?}]}`;
/// throws `Invalid_input` when the structure differs.
inline Landmark_set landmarks_from_json(const Json_value& document)
{
  const Json_value* list = document.member("landmarks");
  if(!list || list->type != Json_value::Type::array) throw Invalid_input("landmark JSON: no \"landmarks\" array");
  Landmark_set set;
  for(const auto& entry : list->array) {
    const Json_value* name = entry.member("name");
    const Json_value* position = entry.member("position");
    if(!name || name->type != Json_value::Type::string) throw Invalid_input("landmark JSON: an entry without a name");
    if(!position || position->type != Json_value::Type::array || position->array.size() != 3)
      throw Invalid_input("landmark JSON: '" + name->string + "' has no [x, y, z] position");
    Landmark l;
    l.name = name->string;
    for(int k = 0; k < 3; ++k) {
      if(position->array[k].type != Json_value::Type::number)
        throw Invalid_input("landmark JSON: '" + name->string + "' has a non-numeric coordinate");
      l.position[k] = position->array[k].number;
    }
    if(const Json_value* vertex = entry.member("vertex"); vertex && vertex->type == Json_value::Type::number) {
      // -1 is "no vertex"; beyond 2^53 a double no longer holds every integer
      if(!(vertex->number >= -1 && vertex->number <= 9007199254740992.0) || vertex->number != std::floor(vertex->number))
        throw Invalid_input("landmark JSON: '" + name->string + "' has a vertex that is not an index");
      l.vertex = std::int64_t(vertex->number);
    }
    if(const Json_value* area = entry.member("area"); area && area->type == Json_value::Type::string) l.area = area->string;
    if(const Json_value* source = entry.member("source"); source && source->type == Json_value::Type::string) l.source = source->string;
    if(const Json_value* c = entry.member("confidence"); c && c->type == Json_value::Type::number) l.confidence = c->number;
    set.landmarks.push_back(l);
  }
  if(const Json_value* missing = document.member("missing"); missing && missing->type == Json_value::Type::array)
    for(const auto& entry : missing->array) {
      const Json_value* name = entry.member("name");
      const Json_value* reason = entry.member("reason");
      if(name && name->type == Json_value::Type::string)
        set.missing.push_back({name->string, reason && reason->type == Json_value::Type::string ? reason->string : ""});
    }
  return set;
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_IO_LANDMARK_IO_H
