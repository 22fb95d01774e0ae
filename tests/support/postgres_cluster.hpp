#pragma once
// A PostgreSQL cluster of the test process's own, started on first use by postgres_cluster.sh
// (initdb in a temporary directory, a unix socket, no TCP) and stopped when the process ends;
// each test takes a fresh database in it. Where PostgreSQL is not installed, available() is
// false and why_not() says so, for the test to skip with that message.
#include <unistd.h>

#include <sys/wait.h>

#include <array>
#include <cctype>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "server/postgres/connection.hpp"

#ifndef DAMBREAK_TEST_SOURCE_DIR
#error "DAMBREAK_TEST_SOURCE_DIR must name the tests folder (postgres_cluster.sh)"
#endif

namespace dambreak::test {

class TempCluster {
 public:
  // A directory of its own (mkdtemp), not one named after the process id: a cluster left behind by
  // a killed run under a reused id made initdb refuse its non-empty directory (seen as a test that
  // failed in 0.07 s under ctest -j2, with 19 such directories in /tmp).
  TempCluster() : dir_(make_fresh_dir()) {
    if (dir_.empty()) {
      why_not_ = "cannot create a temporary directory for the PostgreSQL cluster";
      return;
    }
    const auto err = dir_.string() + ".err";
    const std::string cmd = script() + " start " + dir_.string() + " 2>" + err;
    std::array<char, 512> buf{};
    std::string out;
    FILE* p = ::popen(cmd.c_str(), "r");
    while (p && std::fgets(buf.data(), buf.size(), p)) out += buf.data();
    const int status = p ? ::pclose(p) : -1;
    std::ifstream e(err);
    std::stringstream reason;
    reason << e.rdbuf();
    std::filesystem::remove(err);
    if (status == 0 && !out.empty()) {
      url_ = out.substr(0, out.find('\n'));
    } else {
      why_not_ = reason.str().empty() ? "postgres_cluster.sh start failed" : reason.str();
      not_installed_ = WIFEXITED(status) && WEXITSTATUS(status) == 3;
      std::system((script() + " stop " + dir_.string()).c_str());  // what a failed start left, and the directory
    }
  }
  ~TempCluster() {
    if (!url_.empty()) std::system((script() + " stop " + dir_.string()).c_str());
  }
  TempCluster(const TempCluster&) = delete;
  TempCluster& operator=(const TempCluster&) = delete;

  bool available() const { return !url_.empty(); }
  bool not_installed() const { return not_installed_; }  // a reason to skip; any other failure fails
  const std::string& why_not() const { return why_not_; }
  // A new, empty database (dropped first if a test used the name before); its URL.
  std::string database(std::string name) const {
    for (char& ch : name)
      if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    pg::Connection admin(url_);
    admin.exec("DROP DATABASE IF EXISTS " + name + " WITH (FORCE)");
    admin.exec("CREATE DATABASE " + name);
    return "postgresql://dambreak@/" + name + "?host=" + dir_.string();
  }

 private:
  static std::string script() { return std::string(DAMBREAK_TEST_SOURCE_DIR) + "/support/postgres_cluster.sh"; }
  static std::filesystem::path make_fresh_dir() {
    std::string path = (std::filesystem::temp_directory_path() / "dambreak-pg-XXXXXX").string();
    return ::mkdtemp(path.data()) ? std::filesystem::path(path) : std::filesystem::path();
  }
  std::filesystem::path dir_;
  std::string url_, why_not_;
  bool not_installed_ = false;
};

inline const TempCluster& test_cluster() {
  static const TempCluster cluster;  // one per test process, stopped at its exit
  return cluster;
}

}  // namespace dambreak::test
