// quality.acos: approx — the fitted snippets (scripts/fit-acos.py) meet the error bound each one
// states, the error falls with the degree, and the writer picks the snippet the knob names.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "emit/glsl_writer.h"
#include "emit/template_library.h"
#include "test_util.h"

namespace stylc::test {
namespace {

struct Fit {
  std::vector<double> coefficients;
  double stated_error = 0;
};

// The coefficients and the bound, read back from the snippet itself.
Fit read_fit(int degree) {
  TemplateLibrary lib;
  const std::string text(lib.file("lib/acos_approx" + std::to_string(degree) + ".glsl"));
  Fit fit;
  std::smatch m;
  EXPECT_TRUE(std::regex_search(text, m, std::regex("max abs error ([0-9.e+-]+) rad")));
  fit.stated_error = std::stod(m[1]);
  const size_t body = text.find("sqrt(1.0 - x) * (");
  std::string poly = text.substr(body + 17, text.find(';', body) - body - 17);
  const std::regex number("-?[0-9]+\\.[0-9]+(e-?[0-9]+)?");
  for (auto it = std::sregex_iterator(poly.begin(), poly.end(), number); it != std::sregex_iterator(); ++it)
    fit.coefficients.push_back(std::stod(it->str()));
  return fit;
}

double approx(const Fit& f, double a) {
  const double x = std::min(std::abs(a), 1.0);
  double p = 0;
  for (size_t k = f.coefficients.size(); k-- > 0;) p = p * x + f.coefficients[k];
  const double r = std::sqrt(1 - x) * p;
  return a < 0 ? M_PI - r : r;
}

}  // namespace

TEST(AcosApprox, EveryDegreeMeetsItsStatedBoundAndBetterDegreesAreBetter) {
  double previous = 1;
  for (int d = 1; d <= 7; ++d) {
    const Fit fit = read_fit(d);
    ASSERT_EQ(fit.coefficients.size(), static_cast<size_t>(d + 1)) << d;
    double worst = 0;
    for (int i = -100000; i <= 100000; ++i) {
      const double x = i / 100000.0;
      worst = std::max(worst, std::abs(approx(fit, x) - std::acos(x)));
    }
    // The stated bound is the fit's own measurement (3 significant digits): 1 % of slack.
    EXPECT_LE(worst, fit.stated_error * 1.01) << "degree " << d;
    EXPECT_GT(worst, fit.stated_error * 0.9) << "degree " << d << ": the stated bound is not tight";
    EXPECT_LT(worst, previous / 5) << "degree " << d;
    previous = worst;
    EXPECT_NEAR(approx(fit, 1.0), 0, 1e-12);
    EXPECT_NEAR(approx(fit, -1.0), M_PI, 1e-12);
  }
}

// The default, exact, is the degree-7 fit (float32-accurate on every driver); builtin is the
// driver's own acos.
TEST(AcosApprox, TheKnobPicksTheSnippet) {
  CompileResult exact = compile_text("stylc: 1\nlights: { k: { azimuth: 0, elevation: 0 } }\nlayers: [ { behavior: diffuse } ]\n");
  CompileResult builtin = compile_text(
      "stylc: 1\nquality: { acos: builtin }\nlights: { k: { azimuth: 0, elevation: 0 } }\nlayers: [ { behavior: diffuse } ]\n");
  CompileResult approx = compile_text(
      "stylc: 1\nquality: { acos: approx, acos_degree: 2 }\nlights: { k: { azimuth: 0, elevation: 0 } }\n"
      "layers: [ { behavior: diffuse } ]\n");
  ASSERT_TRUE(exact.ok && approx.ok && builtin.ok) << approx.diagnostics_text;
  EXPECT_NE(builtin.glsl.find("return acos(clamp(x, -1.0, 1.0));"), std::string::npos);
  EXPECT_NE(exact.glsl.find("sqrt(1 - |x|) * P_7(|x|)"), std::string::npos);
  EXPECT_EQ(exact.glsl.find("return acos("), std::string::npos) << "the default does not use the driver's acos";
  EXPECT_NE(approx.glsl.find("sqrt(1 - |x|) * P_2(|x|)"), std::string::npos);
  EXPECT_EQ(approx.glsl.find("return acos("), std::string::npos) << "no built-in acos left";
}

}  // namespace stylc::test
