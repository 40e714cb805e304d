// Configuration: every rejection names the key (and the line), before anything runs.
#include "sandwall/io/config.hpp"

#include <gtest/gtest.h>

#include "sandwall/core/error.hpp"
#include "sandwall/scenarios/scenario.hpp"

using namespace sandwall;

namespace {

// The message of the InputError raised by checking `text` (with optional overrides).
std::string rejection(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    Config c = Config::from_string(text, "test.toml");
    for (const auto& o : overrides) c.set(o);
    run_scenario(c, /*check_only=*/true, false);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

const std::string kValid = "scenario = \"triaxial\"\n[triaxial]\nconfining_stress = 100e3\n";

}  // namespace

TEST(Config, ValidFileIsAccepted) { EXPECT_EQ(rejection(kValid), "accepted"); }

TEST(Config, UnknownKeyIsNamedWithItsLineAndASuggestion) {
  const auto msg = rejection("scenario = \"triaxial\"\n[triaxial]\nconfining_stres = 100e3\n");
  EXPECT_NE(msg.find("test.toml:3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("triaxial.confining_stres"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'triaxial.confining_stress'"), std::string::npos) << msg;
}

TEST(Config, UnknownSectionIsRejected) {
  const auto msg = rejection(kValid + "[specimn]\ntarget_void_ratio = 0.6\n");
  EXPECT_NE(msg.find("specimn.target_void_ratio"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown key"), std::string::npos) << msg;
}

TEST(Config, NegativeStressIsRejectedNamingTheKey) {
  const auto msg = rejection("scenario = \"triaxial\"\n[triaxial]\nconfining_stress = -5e3\n");
  EXPECT_NE(msg.find("test.toml:3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'triaxial.confining_stress'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("> 0"), std::string::npos) << msg;
}

TEST(Config, MinDiameterAboveMaxIsRejectedNamingTheKey) {
  const auto msg = rejection(kValid + "[grains]\nd_min = 8e-3\nd_max = 7e-3\n");
  EXPECT_NE(msg.find("'grains.d_min'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("must not exceed d_max"), std::string::npos) << msg;
}

TEST(Config, FrictionAngleOutsideRangeIsRejected) {
  const auto msg = rejection(kValid + "[material]\nfriction_angle_deg = 90\n");
  EXPECT_NE(msg.find("'material.friction_angle_deg'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[0, 90)"), std::string::npos) << msg;
}

TEST(Config, WrongTypeIsRejectedNamingTheKey) {
  const auto msg = rejection(kValid + "[grains]\ncount = \"many\"\n");
  EXPECT_NE(msg.find("'grains.count'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected an integer"), std::string::npos) << msg;
}

TEST(Config, UnknownChoiceListsTheAllowedValues) {
  const auto msg = rejection(kValid + "[material]\ncontact_model = \"hertz\"\n");
  EXPECT_NE(msg.find("'material.contact_model'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("\"hertz_mindlin\""), std::string::npos) << msg;
}

TEST(Config, InconsistentPreparationIsRejected) {
  const auto msg = rejection(kValid + "[specimen]\ntarget_void_ratio = 0.6\ncompaction_friction_deg = 10\n");
  EXPECT_NE(msg.find("'specimen.compaction_friction_deg'"), std::string::npos) << msg;
}

TEST(Config, MissingScenarioIsRejected) {
  const auto msg = rejection("[triaxial]\nconfining_stress = 1e5\n");
  EXPECT_NE(msg.find("'scenario'"), std::string::npos) << msg;
}

TEST(Config, SyntaxErrorNamesTheLine) {
  const auto msg = rejection("scenario = \"triaxial\"\n[triaxial\n");
  EXPECT_NE(msg.find("test.toml:2"), std::string::npos) << msg;
}

TEST(Config, CommandLineOverrideIsCheckedAndNamed) {
  EXPECT_EQ(rejection(kValid, {"triaxial.confining_stress=50e3"}), "accepted");
  const auto msg = rejection(kValid, {"triaxial.confining_stress=-1"});
  EXPECT_NE(msg.find("--set triaxial.confining_stress"), std::string::npos) << msg;
  const auto unknown = rejection(kValid, {"triaxial.confinig=1"});
  EXPECT_NE(unknown.find("triaxial.confinig"), std::string::npos) << unknown;
}

TEST(Config, EffectiveConfigurationHoldsDefaultsAndOverrides) {
  Config c = Config::from_string(kValid, "test.toml");
  c.set("grains.count=1234");
  run_scenario(c, true, false);
  const std::string eff = c.effective();
  EXPECT_NE(eff.find("count = 1234"), std::string::npos) << eff;
  EXPECT_NE(eff.find("contact_modulus"), std::string::npos) << eff;  // a default, filled in
  EXPECT_NE(eff.find("confining_stress = 100000"), std::string::npos) << eff;
}
