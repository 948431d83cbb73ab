#include "emit/template_library.h"

#include <functional>

namespace stylc {

std::string render(std::string_view text, const std::map<std::string, std::string>& values) {
  std::string out;
  size_t pos = 0;
  while (true) {
    size_t open = text.find("{{", pos);
    if (open == std::string_view::npos) break;
    size_t close = text.find("}}", open + 2);
    if (close == std::string_view::npos) throw TemplateError("unclosed '{{' in template");
    out.append(text.substr(pos, open - pos));
    std::string key(text.substr(open + 2, close - open - 2));
    auto it = values.find(key);
    if (it == values.end()) throw TemplateError("template placeholder '{{" + key + "}}' has no value");
    out += it->second;
    pos = close + 2;
  }
  out.append(text.substr(pos));
  return out;
}

TemplateLibrary::TemplateLibrary() : TemplateLibrary(embedded_templates()) {}

TemplateLibrary::TemplateLibrary(const std::vector<std::pair<std::string_view, std::string_view>>& files) {
  for (const auto& [path, text] : files) files_[std::string(path)] = text;
  auto it = files_.find("nodes.glsl");
  if (it == files_.end()) return;
  std::string_view text = it->second;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    if (line.empty() || line[0] != '@') continue;
    size_t colon = line.find(": ");
    if (colon == std::string_view::npos) throw TemplateError("malformed node template line");
    nodes_[std::string(line.substr(1, colon - 1))] = std::string(line.substr(colon + 2));
  }
}

std::string_view TemplateLibrary::file(const std::string& path) const {
  auto it = files_.find(path);
  if (it == files_.end()) throw TemplateError("missing template file '" + path + "'");
  return it->second;
}

const std::string& TemplateLibrary::node(const std::string& name) const {
  auto it = nodes_.find(name);
  if (it == nodes_.end()) throw TemplateError("missing node template '@" + name + "'");
  return it->second;
}

std::string TemplateLibrary::functions(const std::set<std::string>& wanted,
                                       const std::map<std::string, std::string>& choices,
                                       const std::map<std::string, std::string>& values) const {
  std::string out;
  std::set<std::string> done, visiting;
  std::function<void(const std::string&)> visit = [&](const std::string& abstract) {
    auto choice = choices.find(abstract);
    const std::string name = choice == choices.end() ? abstract : choice->second;
    if (done.count(name)) return;
    if (visiting.count(name)) throw TemplateError("cyclic '// requires:' at lib/" + name + ".glsl");
    visiting.insert(name);
    std::string_view text = file("lib/" + name + ".glsl");
    const std::string_view tag = "// requires:";
    if (text.substr(0, tag.size()) == tag) {
      size_t end = text.find('\n');
      std::string_view deps = text.substr(tag.size(), end - tag.size());
      size_t p = 0;
      while (p < deps.size()) {
        while (p < deps.size() && deps[p] == ' ') ++p;
        size_t q = deps.find(' ', p);
        if (q == std::string_view::npos) q = deps.size();
        if (q > p) visit(std::string(deps.substr(p, q - p)));
        p = q;
      }
      text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
    }
    visiting.erase(name);
    done.insert(name);
    out += '\n';
    if (text.find("{{") == std::string_view::npos) out.append(text);
    else out += render(text, values);
  };
  for (const auto& w : wanted) visit(w);
  return out;
}

}  // namespace stylc
