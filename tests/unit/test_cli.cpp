// The command line as a user meets it: exit codes (0 finished, 2 bad input or usage, 3 interrupted) and
// one clear "error: file:line: ..." line for each kind of bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "support/test_cases.hpp"

namespace {

namespace fs = std::filesystem;

struct Result {
  int code;
  std::string err;
};

fs::path temp_path(const std::string& name) {
  return fs::temp_directory_path() / ("shoal_cli_" + std::to_string(::getpid()) + "_" + name);
}

Result shoal(const std::string& args) {
  const fs::path err = temp_path("stderr.txt");
  const std::string cmd = std::string(SHOAL_BINARY) + " " + args + " >/dev/null 2>" + err.string();
  const int status = std::system(cmd.c_str());
  std::ifstream in(err);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text};
}

std::string write_case(const std::string& name, const std::string& xml) {
  const fs::path p = temp_path(name);
  std::ofstream(p) << xml;
  return p.string();
}

const std::string kGood = shoal::testing::tank_case_2d(0.2, 0.1, 0.02);

TEST(Cli, CheckGoodCase) { EXPECT_EQ(shoal("check " + write_case("good.xml", kGood)).code, 0); }

TEST(Cli, RunFinishes) {
  const fs::path out = temp_path("run");
  const Result r = shoal("run " + write_case("run.xml", kGood) + " -o " + out.string() +
                         " --set TimeMax=0.01 --quiet");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "particles.xdmf"));
}

TEST(Cli, BadInputsExitTwoWithFileAndLine) {
  std::string bad_attr = kGood;
  bad_attr.replace(bad_attr.find("layers="), 7, "layer=");
  std::string bad_xml = "<case dim=\"2\">\n<parameters>\n";
  const struct { std::string name, args, expect; } cases[] = {
      {"unknown-key", write_case("a.xml", kGood) + " --set Visc=1", "error: --set Visc: parameter 'Visc': unknown key"},
      {"unknown-attr", write_case("b.xml", bad_attr), "b.xml:1: <tank>: unknown attribute 'layer'"},
      {"out-of-range", write_case("c.xml", kGood) + " --set gamma=0.5", "value 0.5 is out of range [1, 20]"},
      {"not-a-number", write_case("d.xml", kGood) + " --set dp=abc", "'abc' is not a number"},
      {"unreadable", "/no/such/case.xml", "error: /no/such/case.xml: cannot read the file"},
      {"malformed", write_case("e.xml", bad_xml), "e.xml:"},
      {"memory", write_case("f.xml", kGood) + " --set dp=1e-6", "the case needs about"},
      {"usage", "--frobnicate", "error: usage: unknown command '--frobnicate'"},
      {"bad-option", write_case("g.xml", kGood) + " --bogus", "unknown option '--bogus'"},
      // Whatever the build: without CUDA, without a GPU, or with GPUs but not 63 of them.
      {"no-gpu", write_case("h.xml", kGood) + " --backend cuda --gpu 63", "parameter 'backend': "},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const Result r = shoal((c.name == "usage" ? "" : "check ") + c.args);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("terminate"), std::string::npos) << r.err;
  }
}

TEST(Cli, RestartWithoutACheckpointExitsTwo) {
  const fs::path out = temp_path("norestart");
  fs::remove_all(out);
  const Result r = shoal("run " + write_case("restart.xml", kGood) + " -o " + out.string() + " --restart");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("checkpoint.bin"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no checkpoint to restart from"), std::string::npos) << r.err;
}

TEST(Cli, InterruptExitsThreeAndKeepsOutput) {
  const fs::path out = temp_path("interrupt");
  fs::remove_all(out);
  const std::string file = write_case("long.xml", kGood);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(SHOAL_BINARY, SHOAL_BINARY, "run", file.c_str(), "-o", out.c_str(), "--set", "TimeMax=1000", "--quiet",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  for (int i = 0; i < 100 && !fs::exists(out / "particles.xdmf"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  std::ifstream js(out / "run.json");
  const std::string json((std::istreambuf_iterator<char>(js)), std::istreambuf_iterator<char>());
  EXPECT_NE(json.find("\"status\": \"interrupted\""), std::string::npos) << json;
  EXPECT_TRUE(fs::exists(out / "particles" / "step_0001.h5"));  // the state at the interruption
  EXPECT_TRUE(fs::exists(out / "checkpoint.bin"));               // and what --restart goes on from
}

}  // namespace

namespace {

// docs/xml-reference.md is generated from the parameter table (make docs); it must not drift from it.
TEST(Cli, XmlReferenceIsUpToDate) {
  const fs::path out = temp_path("params.md");
  ASSERT_EQ(std::system((std::string(SHOAL_BINARY) + " params --markdown > " + out.string()).c_str()), 0);
  std::ifstream a(out), b(std::string(SHOAL_SOURCE_DIR) + "/docs/xml-reference.md");
  const std::string table((std::istreambuf_iterator<char>(a)), std::istreambuf_iterator<char>());
  const std::string doc((std::istreambuf_iterator<char>(b)), std::istreambuf_iterator<char>());
  ASSERT_GT(table.size(), 100u);
  EXPECT_NE(doc.find(table), std::string::npos) << "run 'make docs' to regenerate docs/xml-reference.md";
}

}  // namespace

namespace {

// A run whose physics fails (a time step 100x the stable one) exits 1, says which particle failed and
// where, and leaves run.json with status "failed" and the last good state as the last output step.
TEST(Cli, PhysicsFailureExitsOneWithDiagnostic) {
  const fs::path out = temp_path("fail");
  fs::remove_all(out);
  const Result r = shoal("run " + write_case("fail.xml", kGood) + " -o " + out.string() +
                         " --set DtFixed=0.01 --set TimeMax=5");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("error: "), std::string::npos) << r.err;
  EXPECT_TRUE(r.err.find("particle") != std::string::npos) << r.err;
  std::ifstream js(out / "run.json");
  const std::string json((std::istreambuf_iterator<char>(js)), std::istreambuf_iterator<char>());
  EXPECT_NE(json.find("\"status\": \"failed\""), std::string::npos) << json;
  EXPECT_TRUE(fs::exists(out / "particles" / "step_0001.h5"));
}

}  // namespace
