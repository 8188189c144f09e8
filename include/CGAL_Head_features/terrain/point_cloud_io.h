// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_POINT_CLOUD_IO_H
#define CGAL_HEAD_FEATURES_POINT_CLOUD_IO_H

// Airborne point clouds into `Terrain_point_cloud`: LAS 1.0-1.4 (point formats 0-10, read byte by
// byte after the ASPRS LAS 1.4 R15 specification), XYZ/CSV text and PLY (CGAL's PLY reader), a
// small LAS writer, and the usual clean-up before a TIN is built: last returns, classes, z spikes.

#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/internal/declared_counts.h>
#include <CGAL_Head_features/internal/number_parsing.h>
#include <CGAL_Head_features/terrain/terrain_types.h>

#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_2.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>

#include <boost/iterator/counting_iterator.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_terrain
/// options of `read_point_cloud()`.
struct Point_cloud_read_options {
  /// "" chooses the reader from the extension; "las", "xyz" or "ply" forces one (the content is still checked).
  std::string format;
};

/// \ingroup HF_terrain
/// the two LAS layouts `write_las_point_cloud()` produces.
enum class Las_layout {
  version_1_2_format_1,  ///< 28-byte records with GPS time, 3+3 return bits, 5-bit class
  version_1_4_format_6   ///< 30-byte records, 4+4 return bits, 8-bit class, 64-bit point count
};

/// \ingroup HF_terrain
/// options of `write_las_point_cloud()`.
struct Las_write_options {
  Las_layout layout = Las_layout::version_1_2_format_1;
  Eigen::Vector3d scale{0.001, 0.001, 0.001};  ///< quantum of the stored coordinates (mm for metric data)
  /// coordinate = int32 * scale + offset; empty = the bounding box minimum rounded down to a whole unit,
  /// so that int32 covers +-2.1e6 units at mm scale.
  std::optional<Eigen::Vector3d> offset;
  /// written as the OGC WKT record (LASF_Projection 2112) when not empty
  std::string crs_wkt;
  /// written as a GeoKeyDirectoryTag record (LASF_Projection 34735) with ProjectedCSTypeGeoKey when > 0
  int epsg = 0;
};

namespace internal {

inline std::string path_label(const std::filesystem::path& path) { return path.string(); }

[[noreturn]] inline void throw_point_cloud_error(const std::filesystem::path& path, const std::string& what)
{
  throw Io_error(path_label(path) + ": " + what);
}

// not `lower_case`: io/mesh_io.h defines internal::lower_case, and the two readers must be
// includable in one translation unit
inline std::string ascii_lower_case(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return text;
}

// LAS is little endian on every platform; assembling bytes keeps the reader independent of the host.
inline std::uint64_t little_endian_unsigned(const unsigned char* bytes, int n_bytes)
{
  std::uint64_t value = 0;
  for(int i = n_bytes - 1; i >= 0; --i) value = (value << 8) | bytes[i];
  return value;
}
inline std::uint8_t las_u8(const unsigned char* b) { return b[0]; }
inline std::uint16_t las_u16(const unsigned char* b) { return std::uint16_t(little_endian_unsigned(b, 2)); }
inline std::uint32_t las_u32(const unsigned char* b) { return std::uint32_t(little_endian_unsigned(b, 4)); }
inline std::uint64_t las_u64(const unsigned char* b) { return little_endian_unsigned(b, 8); }
inline std::int32_t las_i32(const unsigned char* b)
{
  const std::uint32_t u = las_u32(b);
  std::int32_t i;
  std::memcpy(&i, &u, 4);
  return i;
}
inline double las_f64(const unsigned char* b)
{
  const std::uint64_t u = las_u64(b);
  double d;
  std::memcpy(&d, &u, 8);
  return d;
}

// Minimum record sizes of point data record formats 0-10 (LAS 1.4 R15, section 2.6).
constexpr std::array<std::uint16_t, 11> las_format_record_length{20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};

// Byte offsets in the public header block (LAS 1.4 R15, table 3); 1.0-1.2 end at 227, 1.3 at 235, 1.4 at 375.
namespace las_header {
constexpr std::size_t version_major = 24, version_minor = 25, header_size = 94, offset_to_point_data = 96,
                      vlr_count = 100, point_format = 104, record_length = 105, legacy_point_count = 107, legacy_points_by_return = 111,
                      scale = 131, offset = 155, max_x = 179, waveform_start = 227, evlr_start = 235, evlr_count = 243,
                      point_count = 247, points_by_return = 255;
constexpr std::size_t size_1_2 = 227, size_1_3 = 235, size_1_4 = 375;
} // namespace las_header

inline std::size_t las_minimum_header_size(unsigned minor)
{
  return minor >= 4 ? las_header::size_1_4 : (minor == 3 ? las_header::size_1_3 : las_header::size_1_2);
}

// The coordinate reference system of a LAS file from its "LASF_Projection" records (LAS 1.4 R15,
// section 2.5): the OGC WKT record (id 2112) wins; otherwise the GeoKeyDirectoryTag (id 34735,
// GeoTIFF 1.0 section 2.4: four u16 header values, then key id, location, count, value per key)
// gives the EPSG code of ProjectedCSTypeGeoKey (3072) or else GeographicTypeGeoKey (2048), when
// stored inline (location 0) and not user-defined (32767). Records that run past the region are
// ignored: a CRS is not needed to read the points. Returns "" when none is stated.
inline std::string las_crs_from_records(std::istream& in, std::uint64_t first, std::uint64_t end, std::uint64_t count,
                                        bool extended)
{
  const std::size_t record_header = extended ? 60 : 54;
  std::string wkt;
  int epsg = 0;
  std::uint64_t at = first;
  for(std::uint64_t k = 0; k < count && at + record_header <= end; ++k) {
    std::array<unsigned char, 60> h{};
    in.clear();
    in.seekg(std::streamoff(at));
    in.read(reinterpret_cast<char*>(h.data()), std::streamsize(record_header));
    if(std::size_t(in.gcount()) != record_header) break;
    const std::string user(&h[2], std::find(&h[2], &h[18], 0));
    const unsigned id = las_u16(&h[18]);
    const std::uint64_t length = extended ? las_u64(&h[20]) : las_u16(&h[20]);
    at += record_header;
    if(at + length > end) break;
    if(user == "LASF_Projection" && (id == 2112 || id == 34735) && length < (1u << 24)) {
      std::vector<unsigned char> body(static_cast<std::size_t>(length));
      in.read(reinterpret_cast<char*>(body.data()), std::streamsize(body.size()));
      if(std::size_t(in.gcount()) != body.size()) break;
      if(id == 2112) {
        wkt.assign(body.begin(), std::find(body.begin(), body.end(), '\0'));
      } else if(body.size() >= 8) {
        const std::size_t n_keys = las_u16(&body[6]);
        int projected = 0, geographic = 0;
        for(std::size_t key = 0; key < n_keys && 8 + 8 * key + 8 <= body.size(); ++key) {
          const unsigned char* e = &body[8 + 8 * key];
          const unsigned key_id = las_u16(e), location = las_u16(e + 2), value = las_u16(e + 6);
          if(location != 0 || value == 0 || value == 32767) continue;
          if(key_id == 3072) projected = int(value);
          if(key_id == 2048) geographic = int(value);
        }
        epsg = projected ? projected : geographic;
      }
    }
    at += length;
  }
  while(!wkt.empty() && std::isspace(static_cast<unsigned char>(wkt.back()))) wkt.pop_back();
  if(!wkt.empty()) return wkt;
  return epsg ? "EPSG:" + std::to_string(epsg) : std::string();
}

// What the first bytes of a file say it is, independently of its extension.
inline std::string sniff_point_cloud_content(const std::filesystem::path& path)
{
  std::ifstream in(path, std::ios::binary);
  if(!in) throw_point_cloud_error(path, "cannot open");
  char head[4096];
  in.read(head, sizeof head);
  const std::size_t n = std::size_t(in.gcount());
  const std::string_view text(head, n);
  if(text.substr(0, 4) == "LASF") return "las";
  if(text.substr(0, 4) == "ply\n" || text.substr(0, 5) == "ply\r\n") return "ply";
  if(text.find('\0') != std::string_view::npos) return "binary";
  return "text";
}

inline void check_content_matches(const std::filesystem::path& path, const std::string& expected)
{
  const std::string found = sniff_point_cloud_content(path);
  if(found == expected || (expected == "xyz" && found == "text")) return;
  if(found == "binary" && expected != "xyz") return;  // let the format's own reader name the exact problem
  const std::string description = found == "las" ? "a LAS file" : found == "ply" ? "a PLY file"
                                  : found == "text" ? "a text file" : "binary data";
  throw_point_cloud_error(path, "expected " + expected + " content but the file is " + description);
}

// Parses a whole field as a number; std::from_chars is locale-independent, unlike strtod.
inline bool parse_number(std::string_view field, double& value)
{
  if(!field.empty() && field.front() == '+') field.remove_prefix(1);
  if(field.empty()) return false;
  const auto result = std::from_chars(field.data(), field.data() + field.size(), value);
  return result.ec == std::errc() && result.ptr == field.data() + field.size();
}

inline std::string_view trim(std::string_view s)
{
  while(!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while(!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// Splits on `delimiter`, or on runs of blanks when `delimiter` is ' '.
inline std::vector<std::string_view> split_fields(std::string_view line, char delimiter)
{
  std::vector<std::string_view> fields;
  if(delimiter == ' ') {
    std::size_t i = 0;
    while(i < line.size()) {
      while(i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
      const std::size_t start = i;
      while(i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
      if(i > start) fields.push_back(line.substr(start, i - start));
    }
    return fields;
  }
  std::size_t start = 0;
  for(;;) {
    const std::size_t end = line.find(delimiter, start);
    fields.push_back(trim(line.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start)));
    if(end == std::string_view::npos) break;
    start = end + 1;
  }
  return fields;
}

inline std::string column_name(std::string_view field)
{
  field = trim(field);
  if(field.size() >= 2 && (field.front() == '"' || field.front() == '\'') && field.back() == field.front())
    field = field.substr(1, field.size() - 2);
  // CloudCompare writes its header as "//X,Y,Z,..."
  while(!field.empty() && field.front() == '/') field.remove_prefix(1);
  return ascii_lower_case(std::string(trim(field)));
}

} // namespace internal

/// \ingroup HF_terrain
/// reads a LAS 1.0-1.4 file with point data record format 0-10 into points (int32 * scale + offset),
/// return number, number of returns and classification, after the ASPRS LAS 1.4 R15 specification.
///
/// Formats 0-5 hold the return number and number of returns in bits 0-2 and 3-5 of byte 14 and the
/// class in bits 0-4 of byte 15; formats 6-10 use bits 0-3 and 4-7 of byte 14 and the whole byte 16.
/// Records longer than the format's minimum (extra bytes) are skipped; variable-length records are
/// skipped through the offset to point data, except the projection records, which give `crs` (OGC WKT
/// from record 2112, else "EPSG:n" from the GeoKeys of record 34735, also among the extended records
/// of LAS 1.4). For LAS 1.4 the 64-bit point count is used when it is non-zero, the legacy 32-bit
/// count otherwise. Point data is streamed in blocks, never loaded whole.
/// \throws Io_error "<file>: <what>" when the file is too short, has no "LASF" signature, an unknown
///         version, a compressed (LAZ) or unknown point format, a record length below the format's,
///         no points, a non-finite or zero scale, or fewer bytes than the header announces
inline Terrain_point_cloud read_las_point_cloud(const std::filesystem::path& path)
{
  namespace H = internal::las_header;
  using internal::throw_point_cloud_error;
  std::error_code ec;
  const std::uintmax_t file_size = std::filesystem::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  if(ec || !in) throw_point_cloud_error(path, "cannot open");

  std::array<unsigned char, H::size_1_4> header{};
  in.read(reinterpret_cast<char*>(header.data()), std::streamsize(header.size()));
  const std::size_t n_header_bytes = std::size_t(in.gcount());
  in.clear();
  if(n_header_bytes >= 4 && std::memcmp(header.data(), "LASF", 4) != 0) {
    std::string signature;
    for(int i = 0; i < 4; ++i)
      signature += std::isprint(header[i]) ? std::string(1, char(header[i])) : "\\x" + std::to_string(header[i]);
    throw_point_cloud_error(path, "not a LAS file: the signature is '" + signature + "' instead of 'LASF'");
  }
  if(n_header_bytes < H::size_1_2)
    throw_point_cloud_error(path, "too short for a LAS header: " + std::to_string(file_size) + " bytes, a header needs at least " +
                                      std::to_string(H::size_1_2));

  const unsigned major = header[H::version_major], minor = header[H::version_minor];
  const std::string version = std::to_string(major) + "." + std::to_string(minor);
  if(major != 1 || minor > 4) throw_point_cloud_error(path, "unknown LAS version " + version + " (supported: 1.0 to 1.4)");
  const std::size_t header_size = internal::las_u16(&header[H::header_size]);
  const std::size_t minimum_header = internal::las_minimum_header_size(minor);
  if(header_size < minimum_header)
    throw_point_cloud_error(path, "header size " + std::to_string(header_size) + " is smaller than the " +
                                      std::to_string(minimum_header) + " bytes of a LAS " + version + " header");
  if(n_header_bytes < minimum_header)
    throw_point_cloud_error(path, "too short for a LAS " + version + " header: " + std::to_string(file_size) + " bytes, need " +
                                      std::to_string(minimum_header));

  const unsigned format_byte = header[H::point_format];
  // LASzip marks compressed point data by setting bit 7 (and older writers bit 6) of the format byte.
  if(format_byte & 0xC0u)
    throw_point_cloud_error(path, "point data record format byte " + std::to_string(format_byte) +
                                      " has the compression bit set: LAZ (compressed LAS) is not supported; decompress "
                                      "with laszip/pdal first");
  const unsigned format = format_byte;
  if(format >= internal::las_format_record_length.size())
    throw_point_cloud_error(path, "unsupported point data record format " + std::to_string(format) + " (supported: 0 to 10)");
  const std::size_t record_length = internal::las_u16(&header[H::record_length]);
  if(record_length < internal::las_format_record_length[format])
    throw_point_cloud_error(path, "point data record length " + std::to_string(record_length) + " is smaller than the " +
                                      std::to_string(internal::las_format_record_length[format]) + " bytes of format " +
                                      std::to_string(format));

  std::uint64_t n_points = internal::las_u32(&header[H::legacy_point_count]);
  if(minor >= 4) {
    const std::uint64_t n_points_64 = internal::las_u64(&header[H::point_count]);
    if(n_points_64 != 0) n_points = n_points_64;
  }
  if(n_points == 0) throw_point_cloud_error(path, "contains no points (the header's point count is 0)");

  Eigen::Vector3d scale, offset;
  for(int axis = 0; axis < 3; ++axis) {
    scale[axis] = internal::las_f64(&header[H::scale + 8 * std::size_t(axis)]);
    offset[axis] = internal::las_f64(&header[H::offset + 8 * std::size_t(axis)]);
    const char* name = axis == 0 ? "x" : axis == 1 ? "y" : "z";
    if(!std::isfinite(scale[axis]) || scale[axis] == 0)
      throw_point_cloud_error(path, std::string("invalid ") + name + " scale factor " + std::to_string(scale[axis]) +
                                        " (must be finite and non-zero)");
    if(!std::isfinite(offset[axis]))
      throw_point_cloud_error(path, std::string("invalid ") + name + " offset " + std::to_string(offset[axis]));
  }

  const std::uint64_t point_data_start = internal::las_u32(&header[H::offset_to_point_data]);
  if(point_data_start < header_size)
    throw_point_cloud_error(path, "offset to point data " + std::to_string(point_data_start) + " lies inside the " +
                                      std::to_string(header_size) + "-byte header");
  // Compare in long double-free integer arithmetic; the product cannot overflow for counts < 2^47.
  const std::uint64_t point_data_end = point_data_start + n_points * record_length;
  if(n_points > (std::uint64_t(1) << 47) || point_data_end > file_size)
    throw_point_cloud_error(path, "truncated: the header announces " + std::to_string(n_points) + " points of " +
                                      std::to_string(record_length) + " bytes from byte " + std::to_string(point_data_start) +
                                      " (" + std::to_string(point_data_end) + " bytes in all), but the file has " +
                                      std::to_string(file_size) + " bytes");

  Terrain_point_cloud cloud;
  cloud.source_format = "las " + version + " format " + std::to_string(format);
  cloud.crs = internal::las_crs_from_records(in, header_size, point_data_start, internal::las_u32(&header[H::vlr_count]), false);
  if(minor >= 4 && internal::las_u32(&header[H::evlr_count]) > 0) {
    const std::string extended = internal::las_crs_from_records(in, internal::las_u64(&header[H::evlr_start]), file_size,
                                                                internal::las_u32(&header[H::evlr_count]), true);
    if(!extended.empty() && (cloud.crs.empty() || cloud.crs.rfind("EPSG:", 0) == 0)) cloud.crs = extended;
  }
  in.clear();
  cloud.points.reserve(std::size_t(n_points));
  cloud.return_number.reserve(std::size_t(n_points));
  cloud.number_of_returns.reserve(std::size_t(n_points));
  cloud.classification.reserve(std::size_t(n_points));
  const bool extended_format = format >= 6;

  in.seekg(std::streamoff(point_data_start));
  constexpr std::size_t block_points = 1 << 16;
  std::vector<unsigned char> block;
  for(std::uint64_t first = 0; first < n_points; first += block_points) {
    const std::size_t n_block = std::size_t(std::min<std::uint64_t>(block_points, n_points - first));
    block.resize(n_block * record_length);
    in.read(reinterpret_cast<char*>(block.data()), std::streamsize(block.size()));
    if(std::size_t(in.gcount()) != block.size())
      throw_point_cloud_error(path, "truncated: could not read point " + std::to_string(first + std::uint64_t(in.gcount()) / record_length));
    for(std::size_t i = 0; i < n_block; ++i) {
      const unsigned char* record = block.data() + i * record_length;
      cloud.points.emplace_back(internal::las_i32(record) * scale.x() + offset.x(),
                                internal::las_i32(record + 4) * scale.y() + offset.y(),
                                internal::las_i32(record + 8) * scale.z() + offset.z());
      const unsigned returns = record[14];
      if(extended_format) {
        cloud.return_number.push_back(std::uint8_t(returns & 0x0Fu));
        cloud.number_of_returns.push_back(std::uint8_t(returns >> 4));
        cloud.classification.push_back(record[16]);
      } else {
        cloud.return_number.push_back(std::uint8_t(returns & 0x07u));
        cloud.number_of_returns.push_back(std::uint8_t((returns >> 3) & 0x07u));
        cloud.classification.push_back(record[15] & 0x1Fu);  // bits 5-7 are the synthetic/key-point/withheld flags
      }
    }
  }
  return cloud;
}

/// \ingroup HF_terrain
/// writes `cloud` as an uncompressed LAS file: version 1.2 with point format 1, or version 1.4 with
/// point format 6 (legacy counts zero, as the specification requires for formats 6-10); coordinate =
/// int32 * scale + offset, GPS time 0. The only variable-length records are the CRS of
/// `options.crs_wkt` and `options.epsg`, when given.
///
/// Points without returns are written as return 1 of 1, points without classification as class 0
/// ("created, never classified").
/// \throws Invalid_input when the cloud is empty, a coordinate is not finite or does not fit an int32
///         at the given scale and offset, or a return number or class does not fit the layout's bits
inline void write_las_point_cloud(std::ostream& out, const Terrain_point_cloud& cloud, const Las_write_options& options = {})
{
  namespace H = internal::las_header;
  const bool v14 = options.layout == Las_layout::version_1_4_format_6;
  const std::size_t n = cloud.size();
  if(n == 0) throw Invalid_input("write_las_point_cloud: the point cloud is empty");
  if((!cloud.return_number.empty() && cloud.return_number.size() != n) ||
     (!cloud.number_of_returns.empty() && cloud.number_of_returns.size() != n) ||
     (!cloud.classification.empty() && cloud.classification.size() != n))
    throw Invalid_input("write_las_point_cloud: attribute vectors must be empty or have one entry per point");
  for(int axis = 0; axis < 3; ++axis)
    if(!std::isfinite(options.scale[axis]) || !(options.scale[axis] > 0))
      throw Invalid_input("write_las_point_cloud: scale factors must be finite and positive");

  Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), high = -low;
  for(std::size_t i = 0; i < n; ++i) {
    if(!cloud.points[i].allFinite()) throw Invalid_input("write_las_point_cloud: point " + std::to_string(i) + " is not finite");
    low = low.cwiseMin(cloud.points[i]);
    high = high.cwiseMax(cloud.points[i]);
  }
  const Eigen::Vector3d offset = options.offset ? *options.offset : Eigen::Vector3d(std::floor(low.x()), std::floor(low.y()), std::floor(low.z()));

  const unsigned max_return = v14 ? 15 : 7, max_class = v14 ? 255 : 31;
  const std::size_t header_size = v14 ? H::size_1_4 : H::size_1_2;
  const std::size_t record_length = v14 ? 30 : 28;
  std::vector<unsigned char> header(header_size, 0);
  auto put = [](unsigned char* at, std::uint64_t value, int n_bytes) {
    for(int i = 0; i < n_bytes; ++i) at[i] = (unsigned char)(value >> (8 * i));
  };
  auto put_f64 = [&put](unsigned char* at, double value) {
    std::uint64_t bits;
    std::memcpy(&bits, &value, 8);
    put(at, bits, 8);
  };

  std::array<std::uint64_t, 15> points_by_return{};
  std::vector<unsigned char> records(n * record_length, 0);
  for(std::size_t i = 0; i < n; ++i) {
    unsigned char* record = records.data() + i * record_length;
    for(int axis = 0; axis < 3; ++axis) {
      const double q = std::round((cloud.points[i][axis] - offset[axis]) / options.scale[axis]);
      if(!(q >= double(std::numeric_limits<std::int32_t>::min()) && q <= double(std::numeric_limits<std::int32_t>::max())))
        throw Invalid_input("write_las_point_cloud: point " + std::to_string(i) + " does not fit an int32 at this scale and offset");
      put(record + 4 * axis, std::uint32_t(std::int32_t(q)), 4);
    }
    const unsigned return_number = cloud.return_number.empty() ? 1u : cloud.return_number[i];
    const unsigned n_returns = cloud.number_of_returns.empty() ? 1u : cloud.number_of_returns[i];
    if(return_number > max_return || n_returns > max_return)
      throw Invalid_input("write_las_point_cloud: return " + std::to_string(return_number) + " of " + std::to_string(n_returns) +
                          " at point " + std::to_string(i) + " does not fit (at most " + std::to_string(max_return) + ")");
    const std::int32_t class_value = cloud.classification.empty() ? 0 : cloud.classification[i];
    if(class_value < 0 || unsigned(class_value) > max_class)
      throw Invalid_input("write_las_point_cloud: classification " + std::to_string(class_value) + " at point " + std::to_string(i) +
                          " does not fit the layout (0 to " + std::to_string(max_class) + ")");
    if(return_number >= 1 && return_number <= (v14 ? 15u : 5u)) ++points_by_return[return_number - 1];
    if(v14) {
      record[14] = (unsigned char)(return_number | (n_returns << 4));
      record[16] = (unsigned char)class_value;
    } else {
      record[14] = (unsigned char)(return_number | (n_returns << 3));
      record[15] = (unsigned char)class_value;
    }
  }

  std::vector<unsigned char> vlrs;
  std::uint32_t n_vlrs = 0;
  const auto add_vlr = [&](unsigned id, const std::vector<unsigned char>& body) {
    std::vector<unsigned char> h(54, 0);
    std::memcpy(&h[2], "LASF_Projection", 15);
    put(&h[18], id, 2);
    put(&h[20], body.size(), 2);
    vlrs.insert(vlrs.end(), h.begin(), h.end());
    vlrs.insert(vlrs.end(), body.begin(), body.end());
    ++n_vlrs;
  };
  if(options.epsg > 0) {
    if(options.epsg >= 32767) throw Invalid_input("write_las_point_cloud: EPSG codes above 32766 do not fit a GeoKey");
    // GeoKey directory 1.1.0 with two keys: GTModelTypeGeoKey = projected, ProjectedCSTypeGeoKey = the code
    std::vector<unsigned char> body(24, 0);
    const unsigned values[12] = {1, 1, 0, 2, 1024, 0, 1, 1, 3072, 0, 1, unsigned(options.epsg)};
    for(int i = 0; i < 12; ++i) put(&body[2 * std::size_t(i)], values[i], 2);
    add_vlr(34735, body);
  }
  if(!options.crs_wkt.empty()) {
    if(options.crs_wkt.size() >= 65535) throw Invalid_input("write_las_point_cloud: the WKT is too long for a record");
    std::vector<unsigned char> body(options.crs_wkt.begin(), options.crs_wkt.end());
    body.push_back(0);
    add_vlr(2112, body);
  }

  std::memcpy(header.data(), "LASF", 4);
  put(&header[4 + 2], v14 ? 0x10u : 0u, 2);  // global encoding: LAS 1.4 formats 6-10 require the WKT bit
  header[H::version_major] = 1;
  header[H::version_minor] = v14 ? 4 : 2;
  const char software[] = "CGAL Head Features";
  std::memcpy(&header[58], software, sizeof software - 1);
  put(&header[H::header_size], header_size, 2);
  put(&header[H::offset_to_point_data], header_size + vlrs.size(), 4);
  put(&header[H::vlr_count], n_vlrs, 4);
  header[H::point_format] = v14 ? 6 : 1;
  put(&header[H::record_length], record_length, 2);
  if(!v14) {
    if(n > std::numeric_limits<std::uint32_t>::max()) throw Invalid_input("write_las_point_cloud: too many points for LAS 1.2");
    put(&header[H::legacy_point_count], n, 4);
    for(int r = 0; r < 5; ++r) put(&header[H::legacy_points_by_return + 4 * std::size_t(r)], points_by_return[std::size_t(r)], 4);
  }
  for(int axis = 0; axis < 3; ++axis) {
    put_f64(&header[H::scale + 8 * std::size_t(axis)], options.scale[axis]);
    put_f64(&header[H::offset + 8 * std::size_t(axis)], offset[axis]);
    put_f64(&header[H::max_x + 16 * std::size_t(axis)], high[axis]);
    put_f64(&header[H::max_x + 16 * std::size_t(axis) + 8], low[axis]);
  }
  if(v14) {
    put(&header[H::point_count], n, 8);
    for(int r = 0; r < 15; ++r) put(&header[H::points_by_return + 8 * std::size_t(r)], points_by_return[std::size_t(r)], 8);
  }
  out.write(reinterpret_cast<const char*>(header.data()), std::streamsize(header.size()));
  out.write(reinterpret_cast<const char*>(vlrs.data()), std::streamsize(vlrs.size()));
  out.write(reinterpret_cast<const char*>(records.data()), std::streamsize(records.size()));
}

/// \ingroup HF_terrain
/// reads a text point cloud with one point per line: x y z then ignored extra columns, separated by
/// blanks, commas or semicolons (the separator of the first line is used throughout).
///
/// An optional header line is recognised when one of its first three fields is not a number; it may
/// name the columns `x`, `y`, `z` in any position and a `classification`, `class` or `label` column
/// (integer), otherwise the first three columns are x, y, z. Text after '#' is a comment. With
/// `point_count_line` (Leica .pts) a first line holding a single integer is skipped.
/// \param source_name the file name used in error messages
/// \throws Io_error "<source>: line <n>[, column <c>]: <what>" for a non-numeric field, fewer columns
///         than needed, a NaN or infinite value, a non-integer class, or no points at all
inline Terrain_point_cloud read_xyz_point_cloud(std::istream& in, const std::string& source_name, bool point_count_line = false)
{
  auto fail = [&source_name](std::size_t line_number, const std::string& what) -> void {
    throw Io_error(source_name + ": line " + std::to_string(line_number) + ": " + what);
  };
  Terrain_point_cloud cloud;
  cloud.source_format = "xyz";
  std::array<std::size_t, 3> xyz_column{0, 1, 2};
  std::optional<std::size_t> class_column;
  std::optional<char> delimiter;
  bool first_content_line = true;
  std::string line;
  std::size_t line_number = 0;
  while(std::getline(in, line)) {
    ++line_number;
    std::string_view content(line);
    const std::size_t hash = content.find('#');
    if(hash != std::string_view::npos) content = content.substr(0, hash);
    content = internal::trim(content);
    if(content.empty()) continue;
    if(!delimiter)
      delimiter = content.find(';') != std::string_view::npos ? ';' : content.find(',') != std::string_view::npos ? ',' : ' ';
    const std::vector<std::string_view> fields = internal::split_fields(content, *delimiter);

    if(first_content_line) {
      first_content_line = false;
      double ignored;
      if(point_count_line && fields.size() == 1 && internal::parse_number(fields[0], ignored) && ignored == std::floor(ignored))
        continue;
      bool is_header = false;
      for(std::size_t c = 0; c < std::min<std::size_t>(3, fields.size()); ++c)
        if(!fields[c].empty() && !internal::parse_number(fields[c], ignored)) is_header = true;
      if(is_header) {
        std::vector<std::string> names;
        for(std::string_view f : fields) names.push_back(internal::column_name(f));
        auto find = [&names](std::initializer_list<const char*> wanted) -> std::optional<std::size_t> {
          for(const char* w : wanted)
            for(std::size_t c = 0; c < names.size(); ++c)
              if(names[c] == w) return c;
          return std::nullopt;
        };
        const auto x = find({"x"}), y = find({"y"}), z = find({"z"});
        if(x && y && z) xyz_column = {*x, *y, *z};
        else if(names.size() < 3)
          fail(line_number, "header with " + std::to_string(names.size()) + " column(s), need at least 3 (x y z)");
        class_column = find({"classification", "class", "label"});
        if(class_column) cloud.source_format = "xyz with " + names[*class_column];
        continue;
      }
    }

    const std::size_t needed = std::max({xyz_column[0], xyz_column[1], xyz_column[2], class_column.value_or(0)}) + 1;
    if(fields.size() < needed)
      fail(line_number, std::to_string(fields.size()) + " column(s), need at least " + std::to_string(needed) +
                            (needed == 3 ? " (x y z)" : " (x y z and the classification column)"));
    Eigen::Vector3d p;
    for(int axis = 0; axis < 3; ++axis) {
      const std::size_t c = xyz_column[std::size_t(axis)];
      if(!internal::parse_number(fields[c], p[axis]))
        fail(line_number, "column " + std::to_string(c + 1) + ": '" + std::string(fields[c]) + "' is not a number");
      if(!std::isfinite(p[axis]))
        fail(line_number, "column " + std::to_string(c + 1) + ": non-finite value '" + std::string(fields[c]) + "'");
    }
    cloud.points.push_back(p);
    if(class_column) {
      double value;
      const std::string_view f = fields[*class_column];
      if(!internal::parse_number(f, value) || value != std::floor(value) || std::abs(value) > 2147483647.0)
        fail(line_number, "column " + std::to_string(*class_column + 1) + ": classification '" + std::string(f) + "' is not an integer");
      cloud.classification.push_back(std::int32_t(value));
    }
  }
  if(in.bad()) throw Io_error(source_name + ": read error");
  if(cloud.points.empty()) throw Io_error(source_name + ": contains no points");
  return cloud;
}

/// \ingroup HF_terrain
/// reads the text point cloud in `path` with `read_xyz_point_cloud(std::istream&, ...)`; a `.pts`
/// file may start with its point count.
inline Terrain_point_cloud read_xyz_point_cloud(const std::filesystem::path& path)
{
  std::ifstream in(path);
  if(!in) internal::throw_point_cloud_error(path, "cannot open");
  return read_xyz_point_cloud(in, internal::path_label(path), internal::ascii_lower_case(path.extension().string()) == ".pts");
}

namespace internal {

/// one property of a PLY element: a scalar, or a list with its count type.
struct Ply_property {
  std::string name, type, count_type;  ///< count_type is empty for a scalar
  bool is_list() const { return !count_type.empty(); }
};

struct Ply_element {
  std::string name;
  std::uintmax_t count = 0;
  std::vector<Ply_property> properties;
};

/// whether `type` is one of PLY's integer scalar types.
inline bool is_ply_integer_type(const std::string& type)
{
  return ply_type_size(type) != 0 && type != "float" && type != "float32" && type != "double" && type != "float64";
}

/// the value of a binary PLY scalar of `type` at `bytes`, stored with the file's byte order.
inline double ply_binary_value(const unsigned char* bytes, const std::string& type, bool big_endian)
{
  const std::size_t size = std::size_t(ply_type_size(type));
  unsigned char b[8];
  for(std::size_t i = 0; i < size; ++i) b[i] = bytes[big_endian ? size - 1 - i : i];
  const std::uint64_t u = little_endian_unsigned(b, int(size));
  if(type == "float" || type == "float32") {
    const std::uint32_t u32 = std::uint32_t(u);
    float f;
    std::memcpy(&f, &u32, 4);
    return double(f);
  }
  if(type == "double" || type == "float64") {
    double d;
    std::memcpy(&d, &u, 8);
    return d;
  }
  const bool is_signed = type[0] != 'u';
  if(!is_signed) return double(u);
  const unsigned shift = unsigned(64 - 8 * size);
  return double(std::int64_t(u << shift) >> shift);  // sign-extend
}

/// blank-separated words of a text stream, read in blocks rather than word by word.
class Ply_word_reader {
public:
  explicit Ply_word_reader(std::istream& in) : in_(in) {}
  /// the next word, or false at the end of the data
  bool next(std::string_view& word)
  {
    for(;;) {
      while(position_ < buffer_.size() && is_space(buffer_[position_])) ++position_;
      if(position_ < buffer_.size()) break;
      if(!refill()) return false;
    }
    std::size_t end = position_;
    while(end < buffer_.size() && !is_space(buffer_[end])) ++end;
    while(end == buffer_.size() && !eof_) {  // the word goes on in the next block
      buffer_.erase(0, position_);
      end -= position_;
      position_ = 0;
      if(!append()) break;
      while(end < buffer_.size() && !is_space(buffer_[end])) ++end;
    }
    word = std::string_view(buffer_.data() + position_, end - position_);
    position_ = end;
    return true;
  }

private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
  bool append()
  {
    const std::size_t old = buffer_.size();
    buffer_.resize(old + block);
    in_.read(&buffer_[old], std::streamsize(block));
    buffer_.resize(old + std::size_t(in_.gcount()));
    eof_ = buffer_.size() == old;
    return !eof_;
  }
  bool refill()
  {
    buffer_.clear();
    position_ = 0;
    return append();
  }
  static constexpr std::size_t block = 1 << 20;
  std::istream& in_;
  std::string buffer_;
  std::size_t position_ = 0;
  bool eof_ = false;
};

} // namespace internal

/// \ingroup HF_terrain
/// reads the vertices of a PLY file (ASCII, binary little or big endian): x, y, z and, when
/// present, an integer property `classification` or `label` of any integer type.
///
/// The header is checked first so that a missing coordinate is an error rather than a silent 0,
/// and its counts are checked against the file size before anything is allocated. Properties the
/// pipeline does not use are skipped whatever they hold, so a `nan` in, say, `gps_time` is fine;
/// elements after the vertices are not read.
/// \throws Io_error "<file>: <what>" when the header is malformed, the vertex element or one of x, y,
///         z is missing, there are no vertices, the counts exceed the file, the data is truncated or
///         not numbers, or a coordinate is not finite
inline Terrain_point_cloud read_ply_point_cloud(const std::filesystem::path& path)
{
  using internal::throw_point_cloud_error;
  std::ifstream in(path, std::ios::binary);
  if(!in) throw_point_cloud_error(path, "cannot open");
  std::string format;
  std::vector<internal::Ply_element> elements;
  {
    std::string line;
    if(!std::getline(in, line) || internal::trim(line) != "ply") throw_point_cloud_error(path, "not a PLY file (no 'ply' first line)");
    bool ended = false;
    for(std::size_t n_lines = 0; !ended && n_lines < 100000 && std::getline(in, line); ++n_lines) {
      std::istringstream words{std::string(internal::trim(line))};
      std::string keyword;
      words >> keyword;
      if(keyword == "end_header") ended = true;
      else if(keyword == "format") words >> format;
      else if(keyword == "element") {
        std::string name, count;
        words >> name >> count;
        const auto n = internal::parse_declared_count(count);
        if(!n) throw_point_cloud_error(path, "malformed PLY header line '" + line + "'");
        elements.push_back({name, *n, {}});
      } else if(keyword == "property" && !elements.empty()) {
        internal::Ply_property property;
        words >> property.type;
        if(property.type == "list") words >> property.count_type >> property.type;
        words >> property.name;
        if(internal::ply_type_size(property.type) == 0 ||
           (property.is_list() && !internal::is_ply_integer_type(property.count_type)))
          throw_point_cloud_error(path, "malformed PLY header line '" + line + "'");
        elements.back().properties.push_back(property);
      }
    }
    if(!ended) throw_point_cloud_error(path, "PLY header has no end_header line");
  }
  const bool ascii = format == "ascii", big_endian = format == "binary_big_endian";
  if(!ascii && !big_endian && format != "binary_little_endian")
    throw_point_cloud_error(path, "unknown PLY format '" + format + "' (ascii, binary_little_endian, binary_big_endian)");
  const auto vertex_element = std::find_if(elements.begin(), elements.end(),
                                           [](const internal::Ply_element& e) { return e.name == "vertex" || e.name == "vertices"; });
  if(vertex_element == elements.end()) throw_point_cloud_error(path, "PLY vertex element has no 'x' property");
  const auto find_property = [&](const std::string& name) -> int {
    for(std::size_t i = 0; i < vertex_element->properties.size(); ++i)
      if(vertex_element->properties[i].name == name && !vertex_element->properties[i].is_list()) return int(i);
    return -1;
  };
  int coordinate[3];
  for(int axis = 0; axis < 3; ++axis) {
    const std::string name(1, char('x' + axis));
    coordinate[axis] = find_property(name);
    if(coordinate[axis] < 0) throw_point_cloud_error(path, "PLY vertex element has no '" + name + "' property");
  }
  const std::uintmax_t n_announced = vertex_element->count;
  if(n_announced == 0) throw_point_cloud_error(path, "contains no points (the PLY vertex element is empty)");
  {
    // counts are checked against the file before anything is reserved for them
    std::ifstream header(path, std::ios::binary);
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if(ec) throw_point_cloud_error(path, "cannot determine the file size: " + ec.message());
    if(auto problem = internal::ply_declared_counts_problem(header, size)) throw_point_cloud_error(path, *problem);
  }
  int label = -1;
  std::string label_name;
  for(const std::string name : {"classification", "label"}) {
    const int i = find_property(name);
    if(i >= 0 && internal::is_ply_integer_type(vertex_element->properties[std::size_t(i)].type)) {
      label = i;
      label_name = name;
      break;
    }
  }

  Terrain_point_cloud cloud;
  cloud.source_format = label >= 0 ? "ply with " + label_name : "ply";
  cloud.points.reserve(std::size_t(n_announced));
  if(label >= 0) cloud.classification.reserve(std::size_t(n_announced));
  std::size_t n_read = 0;
  const auto truncated = [&] {
    throw_point_cloud_error(path, "PLY data is truncated or malformed (" + std::to_string(n_read) + " of " +
                                      std::to_string(n_announced) + " vertices read)");
  };
  std::vector<double> values;
  const auto keep_vertex = [&] {
    const Eigen::Vector3d q(values[std::size_t(coordinate[0])], values[std::size_t(coordinate[1])],
                            values[std::size_t(coordinate[2])]);
    if(!q.allFinite())
      throw_point_cloud_error(path, "vertex " + std::to_string(n_read) + " has " +
                                        (q.hasNaN() ? "a NaN" : "an infinite") + " coordinate");
    cloud.points.push_back(q);
    if(label >= 0) {
      const double value = values[std::size_t(label)];
      if(!(std::abs(value) <= double(std::numeric_limits<std::int32_t>::max())) || value != std::floor(value))
        throw_point_cloud_error(path, "vertex " + std::to_string(n_read) + " has the " + label_name + " '" +
                                          std::to_string(value) + "', not an integer");
      cloud.classification.push_back(std::int32_t(value));
    }
    ++n_read;
  };

  if(ascii) {
    internal::Ply_word_reader words(in);
    std::string_view word;
    const auto next_value = [&](double& value) {
      if(!words.next(word)) truncated();
      // any number may stand in a property; whether it must be finite is the caller's choice
      const internal::Number_problem problem = internal::parse_number_text(word, value);
      if(problem == internal::Number_problem::not_a_number || problem == internal::Number_problem::out_of_range)
        truncated();
    };
    for(auto element = elements.begin(); element != std::next(vertex_element); ++element) {
      const bool is_vertex = element == vertex_element;
      for(std::uintmax_t item = 0; item < element->count; ++item) {
        values.assign(element->properties.size(), 0.0);
        for(std::size_t p = 0; p < element->properties.size(); ++p) {
          double value = 0;
          next_value(value);
          if(element->properties[p].is_list()) {
            if(!(value >= 0) || value != std::floor(value)) truncated();
            for(double j = 0; j < value; ++j) next_value(values[p]);
          } else {
            values[p] = value;
          }
        }
        if(is_vertex) keep_vertex();
      }
    }
    return cloud;
  }

  std::vector<unsigned char> item;
  for(auto element = elements.begin(); element != std::next(vertex_element); ++element) {
    const bool is_vertex = element == vertex_element;
    for(std::uintmax_t i = 0; i < element->count; ++i) {
      values.assign(element->properties.size(), 0.0);
      for(std::size_t p = 0; p < element->properties.size(); ++p) {
        const internal::Ply_property& property = element->properties[p];
        unsigned char bytes[8];
        if(property.is_list()) {
          const std::size_t count_size = std::size_t(internal::ply_type_size(property.count_type));
          if(!in.read(reinterpret_cast<char*>(bytes), std::streamsize(count_size))) truncated();
          const double n = internal::ply_binary_value(bytes, property.count_type, big_endian);
          if(!(n >= 0)) truncated();
          in.ignore(std::streamsize(n) * std::streamsize(internal::ply_type_size(property.type)));
          if(!in) truncated();
        } else {
          const std::size_t size = std::size_t(internal::ply_type_size(property.type));
          if(!in.read(reinterpret_cast<char*>(bytes), std::streamsize(size))) truncated();
          values[p] = internal::ply_binary_value(bytes, property.type, big_endian);
        }
      }
      if(is_vertex) keep_vertex();
    }
  }
  return cloud;
}

/// \ingroup HF_terrain
/// reads a point cloud, choosing the reader from the extension (case-insensitive): `.las`, `.xyz`
/// `.txt` `.csv` `.pts`, `.ply`; the file's first bytes must match the chosen format.
/// \throws Io_error "<file>: <what>" for a missing file, an unknown extension, `.laz` (LAZ is not
///         supported; decompress with laszip/pdal first), content of another format, or any error
///         of the format's reader
inline Terrain_point_cloud read_point_cloud(const std::filesystem::path& path, const Point_cloud_read_options& options = {})
{
  using internal::throw_point_cloud_error;
  const std::string extension = internal::ascii_lower_case(path.extension().string());
  if(extension == ".laz")
    throw_point_cloud_error(path, "LAZ (compressed LAS) is not supported; decompress with laszip/pdal first");
  std::error_code ec;
  if(!std::filesystem::is_regular_file(path, ec)) throw_point_cloud_error(path, "no such file");

  std::string format = internal::ascii_lower_case(options.format);
  if(format.empty()) {
    if(extension == ".las") format = "las";
    else if(extension == ".xyz" || extension == ".txt" || extension == ".csv" || extension == ".pts") format = "xyz";
    else if(extension == ".ply") format = "ply";
    else
      throw_point_cloud_error(path, "unknown point cloud extension '" + extension + "' (supported: .las, .xyz, .txt, .csv, .pts, .ply)");
  }
  if(format != "las" && format != "xyz" && format != "ply")
    throw Invalid_input("read_point_cloud: unknown format '" + options.format + "' (las, xyz, ply)");
  internal::check_content_matches(path, format);
  if(format == "las") return read_las_point_cloud(path);
  if(format == "ply") return read_ply_point_cloud(path);
  return read_xyz_point_cloud(path);
}

// ---------------------------------------------------------------------------------------------
// Filters

/// \ingroup HF_terrain
/// options of `filter_point_cloud()`; the steps run in this order, each on what the previous kept.
struct Point_cloud_filter_options {
  bool last_returns_only = false;          ///< keep return_number == number_of_returns (ground lies under the last return)
  std::vector<std::int32_t> keep_classes;  ///< keep only these classes; empty keeps all
  bool remove_z_outliers = false;
  unsigned outlier_neighbours = 16;        ///< k nearest neighbours in xy (kd-tree), the point itself excluded
  double outlier_mad_factor = 6;           ///< t: removed when |z - median| > t * MAD of the neighbours' z
  /// deviations up to this (z units) are never outliers, so a flat roof whose MAD is 0 keeps its noise.
  double outlier_min_deviation = 0.5;
};

/// \ingroup HF_terrain
/// what `filter_point_cloud()` removed.
struct Point_cloud_filter_report {
  std::size_t n_input = 0;
  std::size_t n_not_last_return = 0;
  std::size_t n_other_class = 0;
  std::size_t n_z_outliers_above = 0;  ///< spikes: birds, wires, atmospheric returns
  std::size_t n_z_outliers_below = 0;  ///< pits: multipath returns below the ground
  std::size_t n_kept = 0;
};

/// \ingroup HF_terrain
/// classifies each point as a z outlier: +1 when z exceeds the median z of its k nearest xy neighbours
/// by more than max(t * MAD, min_deviation), -1 when it lies as far below, 0 otherwise.
///
/// MAD is the unscaled median absolute deviation of the neighbours' z around their median (for
/// Gaussian noise MAD = 0.674 sigma, so t = 6 is about 4 sigma); median and MAD ignore the point
/// itself, so one spike cannot mask itself, and a cluster of fewer than k/2 spikes cannot mask each
/// other. Neighbours come from CGAL's `Orthogonal_k_neighbor_search` on the xy projection. On a
/// slope the neighbours' spread grows with slope times neighbour distance, which widens the band
/// instead of flagging the slope. Building corners, where fewer than half the neighbours are on the
/// roof, are flagged: run it on ground or last returns, not on a classified building.
/// \throws Invalid_input when k < 3 or t <= 0 or min_deviation < 0
inline std::vector<std::int8_t> classify_z_outliers(const std::vector<Eigen::Vector3d>& points, unsigned k = 16,
                                                    double mad_factor = 6, double min_deviation = 0.5)
{
  if(k < 3) throw Invalid_input("classify_z_outliers: need at least 3 neighbours, got " + std::to_string(k));
  if(!(mad_factor > 0) || !(min_deviation >= 0))
    throw Invalid_input("classify_z_outliers: the MAD factor must be positive and the minimum deviation non-negative");
  std::vector<std::int8_t> outlier(points.size(), 0);
  if(points.size() < 4) return outlier;
  const unsigned n_neighbours = unsigned(std::min<std::size_t>(k, points.size() - 1));

  using Search_kernel = CGAL::Simple_cartesian<double>;
  using Point_2 = Search_kernel::Point_2;
  std::vector<Point_2> xy;
  xy.reserve(points.size());
  for(const Eigen::Vector3d& p : points) xy.emplace_back(p.x(), p.y());
  using Point_map = decltype(CGAL::make_property_map(xy));
  using Traits = CGAL::Search_traits_adapter<std::size_t, Point_map, CGAL::Search_traits_2<Search_kernel>>;
  using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
  using Tree = typename Search::Tree;
  const Point_map point_map = CGAL::make_property_map(xy);
  Tree tree(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(points.size()),
            typename Tree::Splitter(), Traits(point_map));
  tree.build();
  const typename Search::Distance distance(point_map);

  std::vector<double> z, deviation;
  for(std::size_t i = 0; i < points.size(); ++i) {
    z.clear();
    Search search(tree, xy[i], n_neighbours + 1, 0, true, distance);
    for(const auto& [index, squared_distance] : search) {
      (void)squared_distance;
      if(index != i && z.size() < n_neighbours) z.push_back(points[index].z());
    }
    auto median_of = [](std::vector<double>& values) {
      const std::size_t mid = values.size() / 2;
      std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(mid), values.end());
      double m = values[mid];
      if(values.size() % 2 == 0) m = 0.5 * (m + *std::max_element(values.begin(), values.begin() + std::ptrdiff_t(mid)));
      return m;
    };
    const double median = median_of(z);
    deviation.clear();
    for(double v : z) deviation.push_back(std::abs(v - median));
    const double mad = median_of(deviation);
    const double band = std::max(mad_factor * mad, min_deviation);
    const double d = points[i].z() - median;
    outlier[i] = d > band ? 1 : (d < -band ? -1 : 0);
  }
  return outlier;
}

/// \ingroup HF_terrain
/// removes points from `cloud` in place: non-last returns, classes not in `keep_classes`, then z
/// outliers (`classify_z_outliers()`); attribute vectors stay aligned with the points.
/// \param kept_input_index when given, receives for each kept point its index in the input cloud
/// \throws Invalid_input when last returns or classes are asked for on a cloud without them, or for
///         invalid outlier options
inline Point_cloud_filter_report filter_point_cloud(Terrain_point_cloud& cloud, const Point_cloud_filter_options& options,
                                                    std::vector<std::size_t>* kept_input_index = nullptr)
{
  const std::string format = cloud.source_format.empty() ? std::string("unknown") : cloud.source_format;
  if(options.last_returns_only && !cloud.has_returns())
    throw Invalid_input("last returns only: the point cloud (" + format + ") has no return numbers");
  if(!options.keep_classes.empty() && !cloud.has_classification())
    throw Invalid_input("keep classes: the point cloud (" + format + ") has no classification");

  Point_cloud_filter_report report;
  report.n_input = cloud.size();
  std::vector<std::size_t> kept;
  kept.reserve(cloud.size());
  for(std::size_t i = 0; i < cloud.size(); ++i) {
    if(options.last_returns_only && cloud.return_number[i] != cloud.number_of_returns[i]) {
      ++report.n_not_last_return;
      continue;
    }
    if(!options.keep_classes.empty() &&
       std::find(options.keep_classes.begin(), options.keep_classes.end(), cloud.classification[i]) == options.keep_classes.end()) {
      ++report.n_other_class;
      continue;
    }
    kept.push_back(i);
  }
  if(options.remove_z_outliers) {
    std::vector<Eigen::Vector3d> candidates;
    candidates.reserve(kept.size());
    for(std::size_t i : kept) candidates.push_back(cloud.points[i]);
    const std::vector<std::int8_t> outlier =
        classify_z_outliers(candidates, options.outlier_neighbours, options.outlier_mad_factor, options.outlier_min_deviation);
    std::size_t n = 0;
    for(std::size_t j = 0; j < kept.size(); ++j) {
      if(outlier[j] > 0) ++report.n_z_outliers_above;
      else if(outlier[j] < 0) ++report.n_z_outliers_below;
      else kept[n++] = kept[j];
    }
    kept.resize(n);
  }

  auto compact = [&kept](auto& values) {
    if(values.empty()) return;
    for(std::size_t j = 0; j < kept.size(); ++j) values[j] = values[kept[j]];
    values.resize(kept.size());
  };
  compact(cloud.points);
  compact(cloud.return_number);
  compact(cloud.number_of_returns);
  compact(cloud.classification);
  report.n_kept = kept.size();
  if(kept_input_index) *kept_input_index = std::move(kept);
  return report;
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_POINT_CLOUD_IO_H
