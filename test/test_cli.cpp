// End-to-end runs of the `head_features` tool: outputs exist, parse back and have the right
// counts; bad input exits 2 with one line on stderr; usage errors exit 1; inputs are never
// overwritten.
#include "support/cli_runner.h"
#include "estimator_registry.h"

#include <CGAL/Surface_mesh/IO/PLY.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>

namespace fs = std::filesystem;
namespace HF = CGAL_Head_features;

namespace {

using hf_test::Cli_run;
using hf_test::read_text;

/// whether the tool under test has the `terrain` command (HF_WITH_TERRAIN).
constexpr bool with_terrain = HF_WITH_TERRAIN != 0;

/// a `terrain ...` command line, in a build of the tool without terrain support.
bool needs_missing_terrain(const std::string& args)
{
  return !with_terrain && args.rfind("terrain ", 0) == 0;
}

fs::path scratch()
{
  static const fs::path dir = hf_test::fresh_scratch_directory("hf_cli_test");
  return dir;
}

Cli_run run(const std::string& arguments) { return hf_test::run_head_features(arguments, scratch()); }

std::size_t line_count(const std::string& text)
{
  std::size_t n = 0;
  for(char c : text) n += (c == '\n');
  return n;
}

fs::path sample_head()
{
  return fs::path(HF_SAMPLES_DIR) / "mannequin-devil.off";
}

void write_text(const fs::path& p, const std::string& text)
{
  std::ofstream(p) << text;
}

// A run under a 400 MB address-space limit, so that an allocation sized by a hostile header fails
// instead of succeeding lazily; sanitizers reserve terabytes of shadow memory and cannot run so.
#if defined(__SANITIZE_ADDRESS__)
const char* const memory_limit = "";
#else
const char* const memory_limit = "ulimit -v 400000; ";
#endif

struct Timed_run {
  Cli_run run;
  double seconds = 0;
};

Timed_run run_bounded(const std::string& arguments)
{
  const fs::path out = scratch() / "bounded_stdout.txt", err = scratch() / "bounded_stderr.txt";
  const std::string command = std::string(memory_limit) + "exec " + HF_CLI_PATH + " " + arguments + " > " + out.string() +
                              " 2> " + err.string() + " < /dev/null";
  const auto start = std::chrono::steady_clock::now();
  const int status = std::system(command.c_str());
  Timed_run r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.run.out = read_text(out);
  r.run.err = read_text(err);
  return r;
}

} // namespace

TEST(Cli, CurvatureOnSampleHeadWritesPlyAndCsv)
{
  if(!fs::exists(sample_head())) GTEST_SKIP() << "sample head missing: run ./setup.sh samples";
  const fs::path ply = scratch() / "devil_curvature.ply", csv = scratch() / "devil_curvature.csv";
  const Cli_run r = run("curvature " + sample_head().string() + " --method meyer --quantity mean -o " + ply.string() +
                    " --csv " + csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  HF::Mesh mesh;
  std::ifstream in(ply, std::ios::binary);
  ASSERT_TRUE(CGAL::IO::read_PLY(in, mesh));
  EXPECT_EQ(num_vertices(mesh), 12977u);
  for(const char* name : {"v:k1", "v:k2", "v:mean", "v:gaussian"})
    EXPECT_TRUE((mesh.property_map<HF::Mesh::Vertex_index, double>(name).second)) << name;
  EXPECT_TRUE((mesh.property_map<HF::Mesh::Vertex_index, float>("v:quality").second));
  EXPECT_TRUE((mesh.property_map<HF::Mesh::Vertex_index, CGAL::IO::Color>("v:color").second));
  const std::string table = read_text(csv);
  EXPECT_EQ(table.substr(0, table.find('\n')), "vertex,file_vertex,x,y,z,k1,k2,mean,gaussian,valid");
  EXPECT_EQ(line_count(table), 12977u + 1);
  EXPECT_NE(table.find(",nan,"), std::string::npos);  // the open boundary's vertices
  for(const fs::path& p : fs::directory_iterator(scratch()))
    EXPECT_EQ(p.filename().string().find(".tmp."), std::string::npos) << p;
}

TEST(Cli, SelectReportsSelectionAndComponents)
{
  if(!fs::exists(sample_head())) GTEST_SKIP() << "sample head missing: run ./setup.sh samples";
  const fs::path ply = scratch() / "devil_select.ply";
  const Cli_run r = run("select " + sample_head().string() +
                    " --method meyer --quantity abs_mean --threshold average --ops close:5,open:5 -o " + ply.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("selected "), std::string::npos);
  EXPECT_NE(r.out.find(" components"), std::string::npos);
  HF::Mesh mesh;
  std::ifstream in(ply, std::ios::binary);
  ASSERT_TRUE(CGAL::IO::read_PLY(in, mesh));
  const auto selected = mesh.property_map<HF::Mesh::Vertex_index, std::uint8_t>("v:selected");
  const auto component = mesh.property_map<HF::Mesh::Vertex_index, std::int32_t>("v:component");
  ASSERT_TRUE(selected.second);
  ASSERT_TRUE(component.second);
  std::size_t n_selected = 0;
  for(auto v : vertices(mesh)) {
    n_selected += selected.first[v];
    EXPECT_EQ(selected.first[v] != 0, component.first[v] >= 0);
  }
  EXPECT_NE(r.out.find("selected " + std::to_string(n_selected) + " of 12977"), std::string::npos) << r.out;
}

TEST(Cli, ListsEveryRegisteredEstimator)
{
  const Cli_run r = run("curvature --list");
  ASSERT_EQ(r.exit_code, 0);
  for(const auto& info : HF::estimator_registry()) EXPECT_NE(r.out.find(std::string(info.name)), std::string::npos);
}

TEST(Cli, BadInputExitsTwoWithOneLine)
{
  const fs::path nan_off = scratch() / "nan.off", empty = scratch() / "empty.off", garbage = scratch() / "garbage.obj";
  write_text(nan_off, "OFF\n3 1 0\n0 0 0\nnan 1 0\n0 1 0\n3 0 1 2\n");
  write_text(empty, "");
  write_text(garbage, std::string("\x7f\x01\x02\x03binary", 10));
  for(const std::string& input : {nan_off.string(), empty.string(), garbage.string(), (scratch() / "missing.off").string(),
                                  (scratch() / "mesh.xyz").string()}) {
    const Cli_run r = run("curvature " + input + " -o " + (scratch() / "never.ply").string());
    EXPECT_EQ(r.exit_code, 2) << input << ": " << r.err;
    EXPECT_EQ(line_count(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find(fs::path(input).filename().string()), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(scratch() / "never.ply"));
}

TEST(Cli, UsageErrorsExitOne)
{
  if(!fs::exists(sample_head())) GTEST_SKIP() << "sample head missing: run ./setup.sh samples";
  const std::string in = sample_head().string(), out = " -o " + (scratch() / "u.ply").string();
  for(const std::string& args : {std::string("curvature ") + in + " --method nosuch" + out,
                                 std::string("curvature ") + in + " --bogus" + out,
                                 std::string("curvature ") + in,  // no -o
                                 std::string("select ") + in + " --threshold 5:1" + out,
                                 std::string("select ") + in + " --threshold average --ops grow:3" + out,
                                 std::string("nosuchcommand")}) {
    const Cli_run r = run(args);
    EXPECT_EQ(r.exit_code, 1) << args << ": " << r.err;
    EXPECT_FALSE(r.err.empty());
  }
  EXPECT_EQ(run("curvature --help").exit_code, 0);
  EXPECT_EQ(run("select --help").exit_code, 0);
}

TEST(Cli, UnknownEstimatorParameterIsBadInput)
{
  if(!fs::exists(sample_head())) GTEST_SKIP() << "sample head missing: run ./setup.sh samples";
  const Cli_run r = run("curvature " + sample_head().string() + " --param nosuch=1 -o " + (scratch() / "p.ply").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nosuch"), std::string::npos) << r.err;
}

TEST(Cli, NeverOverwritesTheInput)
{
  const fs::path input = scratch() / "tetra.off";
  const std::string text = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";
  write_text(input, text);
  const Cli_run r = run("curvature " + input.string() + " -o " + (scratch() / "." / "tetra.off").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(read_text(input), text);
}

TEST(Cli, RefusesAnOutputThatIsNotARegularFile)
{
  const fs::path input = scratch() / "tetra_fifo.off";
  write_text(input, "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n");
  const fs::path fifo = scratch() / "out_fifo.ply", link = scratch() / "link_to_fifo.ply";
  fs::remove(fifo);
  fs::remove(link);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  fs::create_symlink(fifo, link);
  for(const fs::path& output : {fifo, link}) {
    const Cli_run r = run("curvature " + input.string() + " -o " + output.string());
    EXPECT_EQ(r.exit_code, 2) << output << ": " << r.err;
    EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << r.err;
  }
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  const Cli_run csv = run("curvature " + input.string() + " -o " + (scratch() / "fifo_ok.ply").string() + " --csv " +
                          fifo.string());
  EXPECT_EQ(csv.exit_code, 2) << csv.err;
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
  if(fs::exists("/dev/null")) {
    const Cli_run device = run("curvature " + input.string() + " -o /dev/null");
    EXPECT_EQ(device.exit_code, 2) << device.err;
    EXPECT_TRUE(fs::is_character_file(fs::symlink_status("/dev/null")));
  }
  // a symlink to a regular file is still written through a rename, as before
  const fs::path regular = scratch() / "regular.ply", regular_link = scratch() / "link_to_regular.ply";
  fs::remove(regular_link);
  write_text(regular, "old");
  fs::create_symlink(regular, regular_link);
  EXPECT_EQ(run("curvature " + input.string() + " -o " + regular_link.string()).exit_code, 0);
}

TEST(Cli, CsvAndPlyOnTheSamePathIsAUsageError)
{
  const fs::path input = scratch() / "tetra_same.off";
  write_text(input, "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n");
  const fs::path out = scratch() / "same.ply";
  fs::remove(out);
  for(const std::string& csv : {out.string(), (scratch() / "." / "same.ply").string()}) {
    const Cli_run r = run("curvature " + input.string() + " -o " + out.string() + " --csv " + csv);
    EXPECT_EQ(r.exit_code, 1) << csv << ": " << r.err;
    EXPECT_NE(r.err.find("same file"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, HugeDeclaredCountsExitTwoQuicklyInBoundedMemory)
{
  const fs::path off = scratch() / "declares_billion.off", max_off = scratch() / "declares_max.off",
                 ply = scratch() / "declares_2_62.ply", cloud = scratch() / "declares_2_31.ply";
  write_text(off, "OFF\n1000000000 1000000000 0\n0 0 0");
  write_text(max_off, "OFF\n18446744073709551615 18446744073709551615 0\n0 0 0");
  std::string bytes = "ply\nformat binary_little_endian 1.0\nelement vertex 4611686018427387905\nproperty float x\n"
                      "property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                      "end_header\n";
  bytes += std::string(36, '\0') + char(3) + std::string(12, '\0');
  std::ofstream(ply, std::ios::binary) << bytes;
  write_text(cloud, "ply\nformat binary_little_endian 1.0\nelement vertex 2147483648\nproperty double x\n"
                    "property double y\nproperty double z\nend_header\n0123456789abcdef01234567");
  const std::string never = " -o " + (scratch() / "never_huge").string();
  for(const std::string& args : {"curvature " + off.string() + never + ".ply", "curvature " + max_off.string() + never + ".ply",
                                 "curvature " + ply.string() + never + ".ply", "terrain " + cloud.string() + never}) {
    if(needs_missing_terrain(args)) continue;
    const Timed_run r = run_bounded(args);
    EXPECT_EQ(r.run.exit_code, 2) << args << ": " << r.run.err;
    EXPECT_NE(r.run.err.find(" vertices"), std::string::npos) << r.run.err;
    EXPECT_EQ(r.run.err.find("internal error"), std::string::npos) << r.run.err;
    EXPECT_LT(r.seconds, 5.0) << args;
  }
}

TEST(Cli, HugePolygonsExitTwoQuicklyInBoundedMemory)
{
  // one face of 10^6 indices took 293 s; a face line's own count was trusted by CGAL's reader
  const fs::path circle = scratch() / "million_gon.obj", pinched = scratch() / "million_pinched.off",
                 count = scratch() / "face_count.off", ply_count = scratch() / "face_count.ply";
  {
    std::ofstream out(circle);
    for(int i = 0; i < 1000000; ++i)
      out << "v " << std::cos(i * 6.283185307179586e-6) << ' ' << std::sin(i * 6.283185307179586e-6) << " 0\n";
    out << 'f';
    for(int i = 1; i <= 1000000; ++i)
      out << ' ' << i;
    out << '\n';
  }
  {
    std::ofstream out(pinched);
    out << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1000000";
    for(int i = 0; i < 1000000; ++i)
      out << ' ' << i % 3;
    out << '\n';
  }
  write_text(count, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3000000000 0 1 2\n");
  std::string bytes = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                      "property float z\nelement face 1\nproperty list int int vertex_indices\nend_header\n";
  bytes += std::string(36, '\0') + std::string("\xff\xff\xff\x7f", 4) + std::string(12, '\0');
  std::ofstream(ply_count, std::ios::binary) << bytes;
  const std::string never = " -o " + (scratch() / "never_polygon.ply").string();
  for(const fs::path& input : {circle, pinched, count, ply_count}) {
    const Timed_run r = run_bounded("curvature " + input.string() + never);
    EXPECT_EQ(r.run.exit_code, 2) << input << ": " << r.run.err;
    EXPECT_NE(r.run.err.find("face 0 "), std::string::npos) << r.run.err;
    EXPECT_LT(r.seconds, 5.0) << input;
  }
}

TEST(Cli, OneLineTextFilesExitTwoInBoundedMemory)
{
  // 40 MB on one line under the 400 MB limit: the diagnosing scans held a copy of the line and a
  // string per word (a 100 MB line took 2.5 GiB), CGAL's OFF reader a double per word
  const fs::path obj = scratch() / "one_line.obj", off = scratch() / "one_line.off";
  std::string line;
  for(int i = 0; i < 2800000; ++i)
    line += "v 0.5 1.5 2.5 ";
  write_text(obj, line + "\n");
  std::string numbers;
  for(int i = 0; i < 10000000; ++i)
    numbers += "0.5 ";
  write_text(off, "OFF\n3 1 0\n" + numbers + "\n1 0 0\n0 1 0\n3 0 1 2\n");
  for(const fs::path& input : {obj, off}) {
    const Timed_run r = run_bounded("curvature " + input.string() + " -o " + (scratch() / "never_line.ply").string());
    EXPECT_EQ(r.run.exit_code, 2) << input << ": " << r.run.err;
    EXPECT_EQ(r.run.err.find("internal error"), std::string::npos) << r.run.err;
    EXPECT_LT(r.seconds, 10.0) << input;
  }
}

TEST(Cli, NumbersOutOfRangeAreUsageErrorsOnTheCommandLineAndBadInputInFiles)
{
  const fs::path tetra = scratch() / "tetra_numbers.off", points = scratch() / "numbers.xyz";
  write_text(tetra, "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n");
  write_text(points, "0 0 0\n1 0 0\n0 1 0\n1 1 1\n");
  const std::string out = " -o " + (scratch() / "numbers_out").string();
  for(const std::string& args : {"terrain " + points.string() + out + " --cell 1e400",
                                 "terrain " + points.string() + out + " --classes 99999999999999999999",
                                 "select " + tetra.string() + out + ".ply --threshold 1e400:",
                                 "render " + tetra.string() + out + ".png --range 0:1e999"}) {
    if(needs_missing_terrain(args)) continue;
    const Cli_run r = run(args);
    EXPECT_EQ(r.exit_code, 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find("out of range"), std::string::npos) << args << ": " << r.err;
  }
  const fs::path config = scratch() / "areas_1e400.json";
  write_text(config, "{\"areas\": {\"eyes\": {\"truncate\": 1e400}}}\n");
  const Cli_run r = run("features " + tetra.string() + out + " --config " + config.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("number overflow parsing '1e400'"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
}

TEST(Cli, CoordinatesTooLargeForTheTerrainAreBadInput)
{
  if(!with_terrain) GTEST_SKIP() << "head_features was built without terrain support";
  // what a LAS scale of 1e300 makes of ordinary integer coordinates
  const fs::path points = scratch() / "huge_coordinates.xyz";
  write_text(points, "0 0 0\n1e303 0 0\n0 1e303 0\n1e303 1e303 1e303\n");
  const Cli_run r = run("terrain " + points.string() + " -o " + (scratch() / "huge_terrain").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("beyond the"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("round_up_to_1_2_5"), std::string::npos) << r.err;
}

TEST(Cli, VersionIsTheProjectVersion)
{
  const Cli_run r = run("--version");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, std::string("head_features ") + HF_PROJECT_VERSION + "\n");
}

TEST(Cli, TerrainCommandsOfABuildWithoutTerrainSaySo)
{
  if(with_terrain) GTEST_SKIP() << "head_features was built with terrain support";
  const std::string out = " -o " + (scratch() / "without_terrain").string();
  for(const std::string& args : {"terrain points.xyz" + out, std::string("terrain --help"), "compare --crowns points.xyz" + out}) {
    const Cli_run r = run(args);
    EXPECT_EQ(r.exit_code, 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find("built without terrain support"), std::string::npos) << args << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(scratch() / "without_terrain"));
}

TEST(Cli, HelpListsTheExitCodes)
{
  for(const std::string& args : {"--help", "curvature --help", "terrain --help"}) {
    if(needs_missing_terrain(args)) continue;
    const Cli_run r = run(args);
    EXPECT_EQ(r.exit_code, 0) << args;
    EXPECT_NE(r.out.find("3 no head found"), std::string::npos) << args << ": " << r.out;
    EXPECT_NE(r.out.find("4 internal error"), std::string::npos) << args << ": " << r.out;
  }
}

TEST(Cli, CsvRowsOfARepairedHeadNameTheirFileVertex)
{
  const fs::path walt = fs::path(HF_SHARED_DATA_DIR) / "WaltHead.obj";
  if(!fs::exists(walt)) GTEST_SKIP() << walt << " is absent (the shared landmark data set is not mounted)";
  const fs::path ply = scratch() / "walt.ply", csv = scratch() / "walt.csv";
  const Cli_run r = run("curvature " + walt.string() + " --quiet -o " + ply.string() + " --csv " + csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(read_text(csv));
  std::string line;
  std::getline(in, line);
  ASSERT_EQ(line.rfind("vertex,file_vertex,", 0), 0u) << line;
  // two non-manifold vertices are duplicated: 8,148 rows, every file_vertex one of the 8,146 in the file
  std::vector<long> file_vertex;
  while(std::getline(in, line)) file_vertex.push_back(std::stol(line.substr(line.find(',') + 1)));
  ASSERT_EQ(file_vertex.size(), 8148u);
  std::vector<int> seen(8146, 0);
  for(long j : file_vertex) {
    ASSERT_TRUE(j >= 0 && j < 8146) << j;
    ++seen[std::size_t(j)];
  }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 0), 0);
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 2), 2);
  EXPECT_EQ(seen[3756], 2);
  HF::Mesh mesh;
  std::ifstream ply_in(ply, std::ios::binary);
  ASSERT_TRUE(CGAL::IO::read_PLY(ply_in, mesh));
  const auto map = mesh.property_map<HF::Mesh::Vertex_index, std::int32_t>("v:file_vertex");
  ASSERT_TRUE(map.second);
  EXPECT_EQ(map.first[HF::Mesh::Vertex_index(8147)], file_vertex[8147]);
}
