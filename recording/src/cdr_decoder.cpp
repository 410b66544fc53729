#include "subtask/recording/cdr_decoder.hpp"

#include <regex>
#include <sstream>

#include "cdr_stream.hpp"

namespace subtask::recording {
namespace {

using Kind = IdlField::Kind;

// The field `type name` declares: its kind and bounds.
IdlField field_of(const std::string& type, const std::string& name) {
  static const std::map<std::string, Kind> kinds{
      {"long", Kind::int32}, {"unsigned long", Kind::uint32}, {"long long", Kind::int64},
      {"unsigned long long", Kind::uint64}, {"float", Kind::float32}, {"double", Kind::float64},
      {"boolean", Kind::boolean}, {"string", Kind::string}};
  if (const auto it = kinds.find(type); it != kinds.end()) return {name, it->second};
  const auto bound = [&](const std::ssub_match& m) {
    if (!m.matched) return 0u;
    if (m.length() > 9) throw DecodeError("IDL field '" + name + "' has a bound too large: " + m.str());
    return static_cast<std::uint32_t>(std::stoul(m.str()));
  };
  std::smatch m;
  if (std::regex_match(type, m, std::regex(R"(string\s*<\s*(\d+)\s*>)"))) return {name, Kind::string, bound(m[1])};
  if (std::regex_match(type, m, std::regex(R"(sequence\s*<\s*double\s*(?:,\s*(\d+)\s*)?>)"))) {
    return {name, Kind::double_sequence, bound(m[1])};
  }
  if (std::regex_match(type, m, std::regex(R"(sequence\s*<\s*string\s*(?:<\s*(\d+)\s*>)?\s*(?:,\s*(\d+)\s*)?>)"))) {
    return {name, Kind::string_sequence, bound(m[2]), bound(m[1])};
  }
  throw DecodeError("IDL field '" + name + "' has type '" + type + "', which the decoder does not support");
}

std::string strip_comments(const std::string& text) {
  return std::regex_replace(std::regex_replace(text, std::regex(R"(//[^\n]*)"), ""),
                            std::regex(R"(/\*[\s\S]*?\*/)"), "");
}


}  // namespace

std::map<std::string, IdlStruct> parse_idl(const std::string& text) {
  std::map<std::string, IdlStruct> out;
  const std::string idl = strip_comments(text);
  // Tokens we care about: module NAME {, struct NAME {, }, and field declarations.
  const std::regex token(R"(module\s+(\w+)\s*\{|struct\s+(\w+)\s*\{|\}\s*;|([^;{}]+);)");
  std::vector<std::string> modules;
  IdlStruct* current = nullptr;
  for (auto it = std::sregex_iterator(idl.begin(), idl.end(), token); it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    if (m[1].matched) {
      modules.push_back(m[1]);
    } else if (m[2].matched) {
      std::string name;
      for (const auto& mod : modules) name += mod + "::";
      name += m[2].str();
      current = &out[name];
      current->name = name;
    } else if (m[3].matched) {
      std::string decl = std::regex_replace(m[3].str(), std::regex(R"(\s+)"), " ");
      decl = std::regex_replace(decl, std::regex(R"(^ | $)"), "");
      if (decl.empty() || decl.rfind("const ", 0) == 0) continue;
      if (!current) throw DecodeError("IDL declaration outside a struct: '" + decl + "'");
      const auto space = decl.find_last_of(' ');
      if (space == std::string::npos) throw DecodeError("IDL field without a type: '" + decl + "'");
      const std::string name = decl.substr(space + 1);
      current->fields.push_back(field_of(decl.substr(0, space), name));
    } else if (current) {
      current = nullptr;  // a struct's closing brace
    } else if (!modules.empty()) {
      modules.pop_back();
    }
  }
  return out;
}

std::vector<IdlValue> decode_cdr(const IdlStruct& type, const std::vector<std::uint8_t>& payload) {
  cdr::Reader in(payload);
  std::vector<IdlValue> values;
  for (const IdlField& f : type.fields) {
    switch (f.kind) {
      case Kind::int32: values.emplace_back(static_cast<std::int64_t>(in.get<std::int32_t>())); break;
      case Kind::uint32: values.emplace_back(static_cast<std::uint64_t>(in.get<std::uint32_t>())); break;
      case Kind::int64: values.emplace_back(in.get<std::int64_t>()); break;
      case Kind::uint64: values.emplace_back(in.get<std::uint64_t>()); break;
      case Kind::float32: values.emplace_back(static_cast<double>(in.get<float>())); break;
      case Kind::float64: values.emplace_back(in.get<double>()); break;
      case Kind::boolean: values.emplace_back(in.get<std::uint8_t>() != 0); break;
      case Kind::string: values.emplace_back(in.string()); break;
      case Kind::double_sequence: {
        const auto n = in.get<std::uint32_t>();
        std::vector<double> seq;
        for (std::uint32_t i = 0; i < n; ++i) seq.push_back(in.get<double>());
        values.emplace_back(std::move(seq));
        break;
      }
      case Kind::string_sequence: {
        const auto n = in.get<std::uint32_t>();
        std::vector<std::string> seq;
        for (std::uint32_t i = 0; i < n; ++i) seq.push_back(in.string());  // each read checks its length
        values.emplace_back(std::move(seq));
        break;
      }
    }
  }
  return values;
}

}  // namespace subtask::recording
