// The options written back as YAML (YamlWriter) with every number in its shortest exact form
// (FormatReal): the resolved scenario.yaml of every run.
#include <yaml-cpp/yaml.h>

#include <charconv>

#include "core/config.h"

namespace grove::core {

void YamlWriter::Real(std::string_view key, double& value, double, double) {
  *out_ << YAML::Key << std::string(key) << YAML::Value << FormatReal(value);
}

void YamlWriter::Integer(std::string_view key, int& value, int, int) {
  *out_ << YAML::Key << std::string(key) << YAML::Value << value;
}

void YamlWriter::Seed(std::string_view key, std::uint64_t& value) {
  *out_ << YAML::Key << std::string(key) << YAML::Value << value;
}

void YamlWriter::Boolean(std::string_view key, bool& value) {
  *out_ << YAML::Key << std::string(key) << YAML::Value << (value ? "true" : "false");
}

void YamlWriter::Name(std::string_view key, std::string& value) {
  *out_ << YAML::Key << std::string(key) << YAML::Value << value;
}

void YamlWriter::Path(std::string_view key, std::string& value) {
  *out_ << YAML::Key << std::string(key) << YAML::Value << YAML::SingleQuoted << value;
}

void YamlWriter::Choice(std::string_view key, std::string& value, std::span<const std::string_view>) {
  *out_ << YAML::Key << std::string(key) << YAML::Value << value;
}

void YamlWriter::RealInterval(std::string_view key, Interval& value, double, double) {
  *out_ << YAML::Key << std::string(key) << YAML::Value << YAML::Flow << YAML::BeginSeq << FormatReal(value.min)
        << FormatReal(value.max) << YAML::EndSeq;
}

void YamlWriter::IntegerInterval(std::string_view key, IntInterval& value, int, int) {
  *out_ << YAML::Key << std::string(key) << YAML::Value << YAML::Flow << YAML::BeginSeq << value.min << value.max << YAML::EndSeq;
}

void YamlWriter::Section(std::string_view key, const std::function<void(FieldVisitor&)>& fields) {
  *out_ << YAML::Key << std::string(key) << YAML::Value << YAML::BeginMap;
  fields(*this);
  *out_ << YAML::EndMap;
}

std::string FormatReal(double value) {
  // Plain decimals read best ("100000", "0.000001"); exponents only for extreme magnitudes.
  char buffer[512];
  auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::fixed);
  if (ec == std::errc() && ptr - buffer <= 20) return std::string(buffer, ptr);
  auto [gptr, gec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  if (gec != std::errc()) return "nan";
  return std::string(buffer, gptr);
}

}  // namespace grove::core
