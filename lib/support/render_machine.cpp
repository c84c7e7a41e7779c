// Machine-readable diagnostics: JSON, SARIF 2.1.0 and GitHub Actions annotations.
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>

#include "tcc/support/diagnostic_render.h"
#include "tcc/support/utf8.h"

namespace tcc {

namespace {

using nlohmann::json;

json LocationJson(const SourceLoc& loc, const SourceManager& sources) {
  json j = json::object();
  if (!loc.valid()) return j;
  j["file"] = sources.path(loc.file);
  if (loc.line) j["line"] = loc.line;
  if (loc.column) j["column"] = loc.column;
  if (loc.length) j["length"] = loc.length;
  if (!loc.path.empty()) j["path"] = loc.path;
  return j;
}

// Load lets no invalid UTF-8 through, but a message may quote a command-line argument:
// replace such bytes with U+FFFD rather than throw (nlohmann's default) and abort.
std::string Dump(const json& doc) {
  return doc.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

std::string_view SarifLevel(Severity s) {
  switch (s) {
    case Severity::kNote:
      return "note";
    case Severity::kWarning:
      return "warning";
    default:
      return "error";
  }
}

// SARIF artifact URIs are URI references: relative to %SRCROOT% (the working directory),
// with '/' separators and reserved characters percent-encoded.
std::string SarifUri(const std::string& path, const std::string& working_directory) {
  namespace fs = std::filesystem;
  fs::path p(path);
  if (p.is_absolute() && !working_directory.empty()) {
    fs::path rel = p.lexically_proximate(working_directory);
    if (!rel.empty()) p = rel;
  }
  std::string s = p.lexically_normal().generic_string();
  std::string out;
  for (unsigned char c : s) {
    if (std::isalnum(c) ||
        std::string_view("-._~/").find(static_cast<char>(c)) != std::string_view::npos) {
      out += static_cast<char>(c);
    } else {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", c);
      out += buf;
    }
  }
  return out;
}

// A region in code points, as the run's columnKind says (loc's columns count bytes).
json SarifRegion(const SourceLoc& loc, uint32_t length, const SourceManager& sources) {
  json region = {{"startLine", loc.line}};
  if (loc.column) {
    std::string_view line = sources.LineText(loc.file, loc.line);
    region["startColumn"] = CodePointColumn(line, loc.column);
    region["endColumn"] = CodePointColumn(line, loc.column + length);
  }
  return region;
}

json SarifPhysicalLocation(const SourceLoc& loc, const SourceManager& sources,
                           const SarifOptions& options) {
  json phys;
  phys["artifactLocation"] = {{"uri", SarifUri(sources.path(loc.file), options.working_directory)},
                              {"uriBaseId", "%SRCROOT%"}};
  if (loc.line) phys["region"] = SarifRegion(loc, loc.length ? loc.length : 1, sources);
  return phys;
}

// Workflow-command escaping (actions/toolkit: escapeData / escapeProperty).
std::string GithubEscape(std::string_view s, bool property) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '%':
        out += "%25";
        break;
      case '\r':
        out += "%0D";
        break;
      case '\n':
        out += "%0A";
        break;
      case ':':
        out += property ? "%3A" : ":";
        break;
      case ',':
        out += property ? "%2C" : ",";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

std::string RenderJson(const std::vector<Diagnostic>& diags, const SourceManager& sources,
                       size_t errors, size_t warnings) {
  json list = json::array();
  for (const Diagnostic& d : diags) {
    json j = LocationJson(d.loc, sources);
    j["severity"] = SeverityName(d.severity) == "fatal error" ? "fatal" : SeverityName(d.severity);
    j["code"] = FormatDiagCode(d.code);
    j["message"] = d.message;
    if (!d.notes.empty()) {
      json notes = json::array();
      for (const DiagNote& n : d.notes) {
        json jn = LocationJson(n.loc, sources);
        jn["message"] = n.message;
        notes.push_back(jn);
      }
      j["notes"] = notes;
    }
    if (d.fix) {
      json fix = LocationJson(d.fix->loc, sources);
      fix["replacement"] = d.fix->replacement;
      j["fix"] = fix;
    }
    list.push_back(j);
  }
  json doc = {{"diagnostics", list}, {"errors", errors}, {"warnings", warnings}};
  return Dump(doc);
}

std::string RenderSarif(const std::vector<Diagnostic>& diags, const SourceManager& sources,
                        const SarifOptions& options) {
  std::map<DiagCode, size_t> rule_index;
  for (const Diagnostic& d : diags) rule_index[d.code] = 0;
  json rules = json::array();
  size_t i = 0;
  for (auto& [code, index] : rule_index) {
    index = i++;
    const DiagCodeInfo& info = GetDiagCodeInfo(code);
    rules.push_back(
        {{"id", FormatDiagCode(code)},
         {"name", std::string(info.name)},
         {"shortDescription", {{"text", std::string(info.summary)}}},
         {"help", {{"text", "See spec/diagnostics.md, section " + FormatDiagCode(code) + "."}}},
         {"defaultConfiguration", {{"level", SarifLevel(info.default_severity)}}}});
  }
  json results = json::array();
  for (const Diagnostic& d : diags) {
    json r = {{"ruleId", FormatDiagCode(d.code)},
              {"ruleIndex", rule_index[d.code]},
              {"level", SarifLevel(d.severity)},
              {"message", {{"text", d.message}}}};
    if (d.loc.valid()) {
      r["locations"] =
          json::array({{{"physicalLocation", SarifPhysicalLocation(d.loc, sources, options)}}});
    }
    json related = json::array();
    int id = 1;
    for (const DiagNote& n : d.notes) {
      json rel = {{"id", id++}, {"message", {{"text", n.message}}}};
      if (n.loc.valid()) rel["physicalLocation"] = SarifPhysicalLocation(n.loc, sources, options);
      related.push_back(rel);
    }
    if (!related.empty()) r["relatedLocations"] = related;
    if (d.fix && d.fix->loc.has_position() && d.fix->loc.column) {
      json region = SarifRegion(d.fix->loc, d.fix->loc.length, sources);
      json replacement = {{"deletedRegion", region},
                          {"insertedContent", {{"text", d.fix->replacement}}}};
      json change = {{"artifactLocation",
                      {{"uri", SarifUri(sources.path(d.fix->loc.file), options.working_directory)},
                       {"uriBaseId", "%SRCROOT%"}}},
                     {"replacements", json::array({replacement})}};
      r["fixes"] =
          json::array({{{"description", {{"text", "replace with '" + d.fix->replacement + "'"}}},
                        {"artifactChanges", json::array({change})}}});
    }
    results.push_back(r);
  }
  json driver = {{"name", "tcc"},
                 {"version", options.tool_version},
                 {"informationUri", "https://example.invalid/tcc"},
                 {"rules", rules}};
  json run = {
      {"tool", {{"driver", driver}}}, {"columnKind", "unicodeCodePoints"}, {"results", results}};
  json log = {{"$schema", "https://json.schemastore.org/sarif-2.1.0.json"},
              {"version", "2.1.0"},
              {"runs", json::array({run})}};
  return Dump(log);
}

std::string RenderGithub(const std::vector<Diagnostic>& diags, const SourceManager& sources) {
  std::string out;
  for (const Diagnostic& d : diags) {
    const char* kind = d.severity == Severity::kNote      ? "notice"
                       : d.severity == Severity::kWarning ? "warning"
                                                          : "error";
    out += "::";
    out += kind;
    std::string props;
    if (d.loc.valid()) {
      props += "file=" + GithubEscape(sources.path(d.loc.file), true);
      if (d.loc.line) props += ",line=" + std::to_string(d.loc.line);
      if (d.loc.column) {
        props += ",col=" + std::to_string(d.loc.column);
        if (d.loc.length) props += ",endColumn=" + std::to_string(d.loc.column + d.loc.length);
      }
      props += ",";
    }
    props += "title=" + FormatDiagCode(d.code);
    out += ' ' + props + "::";
    std::string message = d.message;
    for (const DiagNote& n : d.notes) {
      message += "\n";
      if (n.loc.has_position()) {
        message += sources.path(n.loc.file) + ":" + std::to_string(n.loc.line) + ": ";
      }
      message += "note: " + n.message;
    }
    out += GithubEscape(message, false) + '\n';
  }
  return out;
}

}  // namespace tcc
