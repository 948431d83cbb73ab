#include "resolve/resolve_behavior.h"

#include "diag/suggest.h"
#include "resolve/values.h"

namespace stylc {
namespace {

// The base parametrizations are the op table's (stylc/ops.h): a new one needs no change here.
std::vector<std::string> parametrization_names() {
  std::vector<std::string> out;
  for (const ir::OpInfo* i = ir::op_table_begin(); i != ir::op_table_end(); ++i)
    if (i->parametrization) out.push_back(i->name);
  return out;
}

const ir::OpInfo* parametrization(const std::string& name) {
  const auto op = ir::find_op(name);
  return op && ir::op_info(*op).parametrization ? &ir::op_info(*op) : nullptr;
}

std::vector<std::string> function_names() {
  std::vector<std::string> out = parametrization_names();
  for (const char* f : {"multiply", "screen", "invert", "map", "offset", "texture"}) out.push_back(f);
  return out;
}

std::string list_text(const std::vector<std::string>& names) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return out;
}

template <class T>
int find_named(const std::vector<T>& items, const std::string& name) {
  for (size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return static_cast<int>(i);
  return -1;
}

template <class T>
std::vector<std::string> names_of(const std::vector<T>& items) {
  std::vector<std::string> out;
  for (const auto& i : items) out.push_back(i.name);
  return out;
}

class BehaviorResolver {
 public:
  explicit BehaviorResolver(ResolveContext& ctx) : ctx_(ctx) {}

  std::optional<Behavior> resolve(const ExprSyntax& e) {
    switch (e.kind) {
      case ExprSyntax::Kind::Number: return constant(e);
      case ExprSyntax::Kind::Name: return name(e);
      case ExprSyntax::Kind::Call: return call(e);
    }
    return std::nullopt;
  }

 private:
  std::optional<Behavior> constant(const ExprSyntax& e) {
    if (e.number < 0 || e.number > 1) {
      ctx_.diags.error(e.span, "a constant in a behavior is in [0, 1], got " + format_number(e.number));
      return std::nullopt;
    }
    Behavior b;
    b.op = Behavior::Op::Constant;
    b.span = e.span;
    b.value = e.number;
    return b;
  }

  std::optional<Behavior> name(const ExprSyntax& e) {
    if (parametrization(e.name)) return call(e);
    const std::vector<std::string> bare = parametrization_names();
    const char* kind = find_named(ctx_.style.maps, e.name) >= 0     ? "map"
                       : find_named(ctx_.style.lights, e.name) >= 0 ? "light"
                       : find_named(ctx_.style.noises, e.name) >= 0 ? "noise"
                                                                    : nullptr;
    if (kind) {
      auto& d = ctx_.diags.error(e.span, "'" + e.name + "' is a " + kind + ", not a behavior");
      std::string hint = std::string(kind) == "map"     ? "apply a value map with map(EXPR, " + e.name + ")"
                         : std::string(kind) == "light" ? "use diffuse(" + e.name + ") or specular(" + e.name + ")"
                                                        : "perturb with offset(EXPR, " + e.name + ", SCALE) or texture(EXPR, " + e.name + ")";
      Diagnostics::note(d, e.span, hint);
      return std::nullopt;
    }
    auto& d = ctx_.diags.error(e.span, "unknown name '" + e.name + "' in behavior");
    if (auto m = closest_match(e.name, bare)) Diagnostics::note(d, e.span, "did you mean '" + *m + "'?");
    else Diagnostics::note(d, e.span, "base parametrizations are " + list_text(bare));
    return std::nullopt;
  }

  bool arity(const ExprSyntax& e, size_t lo, size_t hi, const char* shape) {
    if (e.args.size() >= lo && e.args.size() <= hi) return true;
    auto& d = ctx_.diags.error(e.span, "'" + e.name + "' takes " +
                                           (lo == hi ? std::to_string(lo) : hi == SIZE_MAX ? "at least " + std::to_string(lo)
                                                                                          : std::to_string(lo) + " or " + std::to_string(hi)) +
                                           (hi == 1 || (lo == 1 && hi == SIZE_MAX) ? " argument" : " arguments") + ", got " +
                                           std::to_string(e.args.size()));
    Diagnostics::note(d, e.span, std::string("usage: ") + shape);
    return false;
  }

  // An argument that must be a plain name of a light/map/noise.
  const ExprSyntax* name_arg(const ExprSyntax& e, size_t i, const char* kind) {
    const ExprSyntax& a = e.args[i];
    if (a.kind == ExprSyntax::Kind::Name) return &a;
    ctx_.diags.error(a.span, std::string("argument ") + std::to_string(i + 1) + " of '" + e.name + "' is a " + kind + " name");
    return nullptr;
  }

  template <class T>
  int lookup(const ExprSyntax& a, const std::vector<T>& items, const char* kind) {
    int i = find_named(items, a.name);
    if (i >= 0) return i;
    auto& d = ctx_.diags.error(a.span, std::string("unknown ") + kind + " '" + a.name + "'");
    auto names = names_of(items);
    if (auto m = closest_match(a.name, names)) Diagnostics::note(d, a.span, "did you mean '" + *m + "'?");
    else if (items.empty()) Diagnostics::note(d, a.span, std::string("the style defines no ") + kind + "s");
    return -1;
  }

  std::optional<Behavior> light_param(const ExprSyntax& e, ir::Op op) {
    if (!arity(e, 0, 1, (e.name + "(LIGHT)").c_str())) return std::nullopt;
    Behavior b;
    b.op = Behavior::Op::Parametrization;
    b.parametrization = op;
    b.span = e.span;
    const auto& lights = ctx_.style.lights;
    if (e.args.empty()) {
      if (lights.size() == 1) {
        b.ref = 0;
        return b;
      }
      if (lights.empty()) {
        auto& d = ctx_.diags.error(e.span, "'" + e.name + "' needs a light, and the style has no 'lights'");
        Diagnostics::note(d, e.span, "add lights: { key: { azimuth: 35, elevation: 40 } }");
      } else {
        std::string list;
        for (const auto& l : lights) list += (list.empty() ? "" : ", ") + l.name;
        auto& d = ctx_.diags.error(e.span, "'" + e.name + "' needs a light name: the style has " +
                                               std::to_string(lights.size()) + " lights");
        Diagnostics::note(d, e.span, "write " + e.name + "(NAME) with one of: " + list);
      }
      return std::nullopt;
    }
    const ExprSyntax* a = name_arg(e, 0, "light");
    if (!a) return std::nullopt;
    b.ref = lookup(*a, lights, "light");
    if (b.ref < 0) return std::nullopt;
    return b;
  }

  std::optional<Behavior> call(const ExprSyntax& e) {
    using Op = Behavior::Op;
    const std::string& f = e.name;
    Behavior b;
    b.span = e.span;
    if (const ir::OpInfo* p = parametrization(f)) {
      if (p->ref == ir::RefKind::Light) return light_param(e, p->op);
      if (!arity(e, 0, 0, (f + " (no arguments)").c_str())) return std::nullopt;
      b.op = Op::Parametrization;
      b.parametrization = p->op;
      return b;
    }
    if (f == "multiply" || f == "screen") {
      if (!arity(e, 1, SIZE_MAX, f == "multiply" ? "multiply(a, b, ...) or a * b" : "screen(a, b, ...)")) return std::nullopt;
      b.op = f == "multiply" ? Op::Multiply : Op::Screen;
      return with_args(b, e, 0, e.args.size());
    }
    if (f == "invert") {
      if (!arity(e, 1, 1, "invert(a)")) return std::nullopt;
      b.op = Op::Invert;
      return with_args(b, e, 0, 1);
    }
    if (f == "map") {
      if (!arity(e, 2, 2, "map(EXPR, VALUE_MAP)")) return std::nullopt;
      b.op = Op::Map;
      auto inner = with_args(b, e, 0, 1);
      const ExprSyntax* m = name_arg(e, 1, "map");
      if (!m) return std::nullopt;
      int ref = lookup(*m, ctx_.style.maps, "map");
      if (ref < 0 || !inner || ctx_.style.maps[ref].broken) return std::nullopt;
      if (ctx_.style.maps[ref].kind != MapKind::Value) {
        auto& d = ctx_.diags.error(m->span, "'" + m->name + "' is a color map; map() takes a value map");
        Diagnostics::note(d, ctx_.style.maps[ref].span, "a layer's colors come from 'color_map: " + m->name + "'");
        return std::nullopt;
      }
      inner->ref = ref;
      return inner;
    }
    if (f == "offset" || f == "texture") {
      const bool is_offset = f == "offset";
      if (!arity(e, is_offset ? 3 : 2, is_offset ? 3 : 2, is_offset ? "offset(EXPR, NOISE, SCALE)" : "texture(EXPR, NOISE)"))
        return std::nullopt;
      b.op = is_offset ? Op::Offset : Op::Texture;
      auto inner = with_args(b, e, 0, 1);
      const ExprSyntax* n = name_arg(e, 1, "noise");
      if (!n) return std::nullopt;
      int ref = lookup(*n, ctx_.style.noises, "noise");
      if (is_offset) {
        const ExprSyntax& s = e.args[2];
        if (s.kind != ExprSyntax::Kind::Number) {
          ctx_.diags.error(s.span, "the scale of 'offset' is a number");
          return std::nullopt;
        }
        if (s.number < -16 || s.number > 16) {
          ctx_.diags.error(s.span, "the scale of 'offset' must be in [-16, 16], got " + format_number(s.number));
          return std::nullopt;
        }
        if (inner) inner->value = s.number;
      }
      if (ref < 0 || !inner) return std::nullopt;
      inner->ref = ref;
      return inner;
    }
    auto& d = ctx_.diags.error(e.span, "unknown function '" + f + "'");
    if (auto m = closest_match(f, function_names())) Diagnostics::note(d, e.span, "did you mean '" + *m + "'?");
    return std::nullopt;
  }

  std::optional<Behavior> with_args(Behavior b, const ExprSyntax& e, size_t begin, size_t end) {
    bool ok = true;
    for (size_t i = begin; i < end; ++i) {
      auto a = resolve(e.args[i]);
      if (a) b.args.push_back(std::move(*a));
      else ok = false;
    }
    if (!ok) return std::nullopt;
    return b;
  }

  ResolveContext& ctx_;
};

}  // namespace

std::optional<Behavior> resolve_behavior(ResolveContext& ctx, const ExprSyntax& expr) {
  return BehaviorResolver(ctx).resolve(expr);
}

}  // namespace stylc
