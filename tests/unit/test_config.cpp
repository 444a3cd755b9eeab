// YAML validation: one bad fixture per error kind, each with its code and file:line:column;
// all errors of a file reported together; defaults filled into the resolved configuration.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "madem/config/schema.hpp"
#include "madem/table/analytic_table.hpp"

using namespace madem;
using namespace madem::config;

namespace {
const std::string fixtures = std::string(MADEM_TEST_FIXTURES) + "/bad_config/";

ConfigError load_error(const std::string& name) {
  try {
    Document d = Document::load_file(fixtures + name, table::analytic_table_schema());
    table::analytic_table_spec_from(d);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << name << " was accepted";
  return ConfigError({});
}

struct Case {
  const char* file;
  ErrorCode code;
  int line, column;
  const char* text;
};
}  // namespace

class BadConfig : public ::testing::TestWithParam<Case> {};

TEST_P(BadConfig, ReportsCodeLocationAndText) {
  const Case c = GetParam();
  const ConfigError e = load_error(c.file);
  ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
  const Diagnostic& d = e.diagnostics()[0];
  EXPECT_EQ(d.code, c.code) << e.what();
  EXPECT_EQ(d.file, fixtures + c.file);
  EXPECT_EQ(d.line, c.line) << e.what();
  EXPECT_EQ(d.column, c.column) << e.what();
  EXPECT_NE(d.message.find(c.text), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find(fixtures + c.file + ":" + std::to_string(c.line) + ":"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, BadConfig,
    ::testing::Values(
        Case{"unknown_key.yaml", ErrorCode::unknown_key, 6, 3,
             "unknown key 'hamaker_constant_J' in section 'adhesion' (allowed: work_of_adhesion_mJ_per_m2"},
        Case{"missing_key.yaml", ErrorCode::missing_key, 9, 5, "missing required key 'body2' in section 'pairs[0]'"},
        Case{"wrong_type.yaml", ErrorCode::wrong_type, 7, 53, "must be a finite number, got 'soft'"},
        Case{"out_of_range.yaml", ErrorCode::out_of_range, 7, 53, "value 0.7 for 'materials.silica.poisson_ratio' is out of range (-1, 0.5]"},
        Case{"invalid_choice.yaml", ErrorCode::invalid_choice, 2, 6, "invalid value 'johnson' for 'law' (allowed: hertz, dmt, jkr, maugis_dugdale)"},
        Case{"unsupported_version.yaml", ErrorCode::unsupported_version, 1, 10, "unsupported version 3 (this program reads version 1)"},
        Case{"syntax.yaml", ErrorCode::syntax, 11, 10, "YAML syntax"},
        Case{"duplicate_key.yaml", ErrorCode::duplicate_key, 3, 1, "duplicate key 'law'"},
        Case{"invalid_reference.yaml", ErrorCode::invalid_reference, 11, 12, "unknown material 'glass' (defined: rigid, silica)"}));

TEST(Config, AllErrorsOfAFileAtOnce) {
  const ConfigError e = load_error("several_errors.yaml");
  ASSERT_EQ(e.diagnostics().size(), 3u) << e.what();
  EXPECT_TRUE(e.has(ErrorCode::invalid_choice));
  EXPECT_TRUE(e.has(ErrorCode::unknown_key));
  EXPECT_TRUE(e.has(ErrorCode::out_of_range));
}

#if defined(__SANITIZE_ADDRESS__)
#define MADEM_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MADEM_TEST_ASAN 1
#endif
#endif
// yaml-cpp 0.7's LoadAll never returns on a ',' outside a flow collection: it appends null
// documents until memory runs out (jbeder/yaml-cpp#1040; a 693-byte config took 24 GB, found by
// fuzzing the validation pass). The loader must answer with a syntax error at the comma. Each
// case runs in a child process with an alarm (and, without a sanitizer, a 1 GiB address
// space), so that a regression fails here instead of exhausting the machine.
TEST(Config, StrayCommaIsASyntaxErrorNotAnEndlessLoad) {
  struct Case {
    const char* text;
    int line, column;
    const char* what;
  };
  const Case cases[] = {{",", 1, 1, "YAML syntax: unexpected ','"},
                        {"# a comment\n,version: 1\n", 2, 1, "YAML syntax: unexpected ','"},
                        {"\n,\n", 2, 1, "YAML syntax: unexpected ','"},
                        {",,", 1, 1, "YAML syntax: unexpected ','"},
                        {"version: 1\n---\n,", 3, 1, "a second YAML document"},
                        {"version: 1\n---\nversion: 2\n", 3, 1, "a second YAML document"}};
  for (const Case& c : cases) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
#if !defined(MADEM_TEST_ASAN)
      const rlimit space{1ul << 30, 1ul << 30};
      setrlimit(RLIMIT_AS, &space);
#endif
      alarm(20);
      try {
        (void)Document::load_string(c.text, "stray.yaml", table::analytic_table_schema());
        _exit(2);  // accepted
      } catch (const ConfigError& e) {
        const Diagnostic& d = e.diagnostics().front();
        _exit(d.code == ErrorCode::syntax && d.line == c.line && d.column == c.column &&
                      d.message.find(c.what) != std::string::npos
                  ? 0
                  : 3);
      } catch (...) {
        _exit(4);  // (std::bad_alloc: the endless load under the address-space bound)
      }
    }
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
        << "'" << c.text << "': "
        << (WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                                : "exit " + std::to_string(WEXITSTATUS(status)) +
                                      " (2 accepted, 3 another error or place, 4 another exception)");
  }
}

TEST(Config, MissingFile) {
  try {
    Document::load_file(fixtures + "no_such_file.yaml", table::analytic_table_schema());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_TRUE(e.has(ErrorCode::io));
    EXPECT_NE(std::string(e.what()).find("no_such_file.yaml: error: cannot read"), std::string::npos);
  }
}

TEST(Config, GoodFileResolvesDefaults) {
  Document d = Document::load_file(std::string(MADEM_TEST_FIXTURES) + "/good_config/silica_md_w7.yaml",
                                   table::analytic_table_schema());
  const table::AnalyticTableSpec s = table::analytic_table_spec_from(d);
  EXPECT_EQ(s.pairs.size(), 3u);
  EXPECT_NEAR(s.work_of_adhesion, 7 * 0.10962, 1e-15);
  EXPECT_EQ(s.pairs[0].radii_nm.size(), 9u);
  EXPECT_DOUBLE_EQ(s.pairs[0].radii_nm.front(), 3.0);
  EXPECT_NEAR(s.pairs[0].radii_nm.back(), 7.0, 1e-12);
  // resolved YAML carries defaults not written in the file
  const std::string resolved = d.resolved_yaml();
  EXPECT_NE(resolved.find("max_approach_over_radius: 0.6"), std::string::npos) << resolved;
  // and parses back to the same specification
  Document again = Document::load_string(resolved, "resolved", table::analytic_table_schema());
  EXPECT_EQ(table::analytic_table_spec_from(again).pairs[2].radii_nm, s.pairs[2].radii_nm);
}

TEST(Config, SchemaDescriptionListsKeysAndRanges) {
  const std::string text = describe(table::analytic_table_schema());
  EXPECT_NE(text.find("poisson_ratio: number in (-1, 0.5] (required)"), std::string::npos) << text;
  EXPECT_NE(text.find("law: one of hertz dmt jkr maugis_dugdale"), std::string::npos) << text;
}
