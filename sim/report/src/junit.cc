#include "sim/report/junit.h"

#include <sstream>

#include <pugixml.hpp>

namespace romie::sim {

namespace {

// XML 1.0 allows no control characters but tab, newline and return; a child's stderr may hold
// any (terminal colours), so they become '?'
std::string xml_safe(const std::string& text) {
  std::string out = text;
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') c = '?';
  return out;
}

void property(pugi::xml_node props, const char* name, const std::string& value) {
  pugi::xml_node p = props.append_child("property");
  p.append_attribute("name") = name;
  p.append_attribute("value") = xml_safe(value).c_str();
}

std::string seconds(double s) {
  std::ostringstream out;
  out.precision(3);
  out << std::fixed << s;
  return out.str();
}

}  // namespace

std::string junit_xml(const std::vector<ScenarioResult>& results, const std::string& romie_version) {
  pugi::xml_document doc;
  pugi::xml_node decl = doc.prepend_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  pugi::xml_node all = doc.append_child("testsuites");
  all.append_attribute("name") = "romie check";
  std::size_t tests = 0, failures = 0, errors = 0;
  double time = 0;
  for (const ScenarioResult& r : results) {
    pugi::xml_node suite = all.append_child("testsuite");
    suite.append_attribute("name") = xml_safe(r.name).c_str();
    std::size_t suite_failures = 0;
    for (const Verdict& v : r.verdicts) suite_failures += v.ok() ? 0 : 1;
    const std::size_t suite_tests = r.is_error() ? 1 : r.verdicts.size();
    suite.append_attribute("tests") = suite_tests;
    suite.append_attribute("failures") = r.is_error() ? 0 : suite_failures;
    suite.append_attribute("errors") = r.is_error() ? 1 : 0;
    suite.append_attribute("skipped") = 0;
    suite.append_attribute("time") = seconds(r.wall_time_s).c_str();
    pugi::xml_node props = suite.append_child("properties");
    property(props, "scenario", r.path);
    property(props, "run_directory", r.run_directory);
    property(props, "seed", std::to_string(r.seed));
    property(props, "romie", romie_version);
    if (r.is_error()) {
      pugi::xml_node tc = suite.append_child("testcase");
      tc.append_attribute("name") = "run";
      tc.append_attribute("classname") = xml_safe(r.name).c_str();
      pugi::xml_node e = tc.append_child("error");
      e.append_attribute("type") = to_string(r.status);
      e.append_attribute("message") = xml_safe(r.error).c_str();
    }
    for (const Verdict& v : r.is_error() ? std::vector<Verdict>{} : r.verdicts) {
      pugi::xml_node tc = suite.append_child("testcase");
      tc.append_attribute("name") = xml_safe(v.name).c_str();
      tc.append_attribute("classname") = xml_safe(r.name).c_str();
      const std::string message = "expected " + std::string(v.must_fail ? "to fail " : "") + v.expected + ", got " + v.actual;
      if (!v.ok()) {
        pugi::xml_node f = tc.append_child("failure");
        f.append_attribute("type") = v.must_fail ? "held_but_must_fail" : "expectation";
        f.append_attribute("message") = xml_safe(message).c_str();
      } else {
        tc.append_child("system-out").text() = xml_safe(message).c_str();
      }
    }
    tests += suite_tests;
    failures += r.is_error() ? 0 : suite_failures;
    errors += r.is_error() ? 1 : 0;
    time += r.wall_time_s;
  }
  all.append_attribute("tests") = tests;
  all.append_attribute("failures") = failures;
  all.append_attribute("errors") = errors;
  all.append_attribute("time") = seconds(time).c_str();
  std::ostringstream out;
  doc.save(out, "  ", pugi::format_default, pugi::encoding_utf8);
  return out.str();
}

}  // namespace romie::sim
