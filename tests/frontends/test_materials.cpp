// Tests of frontends/viewer/materials.h: the compiled-in presets.
#include "frontends/viewer/materials.h"

#include <gtest/gtest.h>
#include <set>

namespace facet {
namespace {

TEST(Materials, TableHasEveryPresetOnceInFileOrder) {
    auto presets = materialPresets();
    ASSERT_EQ(presets.size(), 24u);
    EXPECT_EQ(presets.front().name, "emerald");
    EXPECT_EQ(presets.back().name, "yellow-rubber");
    std::set<std::string_view> names;
    for (const MaterialPreset& p : presets) EXPECT_TRUE(names.insert(p.name).second) << p.name;
    EXPECT_EQ(names.count(kDefaultMaterialName), 0u);
    std::vector<std::string> all = materialNames();
    ASSERT_EQ(all.size(), 25u);
    EXPECT_EQ(all[0], "default");
    EXPECT_EQ(all[9], "chrome");
}

TEST(Materials, PresetBecomesGlMaterialWithExponentTimes128) {
    std::optional<Material> chrome = findMaterial("chrome");
    ASSERT_TRUE(chrome.has_value());
    EXPECT_EQ(chrome->ambient, glm::vec4(0.25f, 0.25f, 0.25f, 1));
    EXPECT_EQ(chrome->diffuse, glm::vec4(0.4f, 0.4f, 0.4f, 1));
    EXPECT_EQ(chrome->specular, glm::vec4(0.774597f, 0.774597f, 0.774597f, 1));
    EXPECT_EQ(chrome->emission, glm::vec4(0, 0, 0, 1));
    EXPECT_EQ(chrome->shininess, 0.6f * 128.0f);

    std::optional<Material> brass = findMaterial("brass");
    ASSERT_TRUE(brass.has_value());
    EXPECT_EQ(brass->diffuse, glm::vec4(0.780392f, 0.568627f, 0.113725f, 1));
    EXPECT_EQ(brass->shininess, 0.21794872f * 128.0f);

    std::optional<Material> rubber = findMaterial("black-rubber");
    ASSERT_TRUE(rubber.has_value());
    EXPECT_EQ(rubber->shininess, 10.0f); // 0.078125 * 128 exactly
}

TEST(Materials, DefaultIsGlDefaultMaterial) {
    std::optional<Material> m = findMaterial("default");
    ASSERT_TRUE(m.has_value());
    EXPECT_EQ(m->ambient, glm::vec4(0.2f, 0.2f, 0.2f, 1));
    EXPECT_EQ(m->diffuse, glm::vec4(0.8f, 0.8f, 0.8f, 1));
    EXPECT_EQ(m->specular, glm::vec4(0, 0, 0, 1));
    EXPECT_EQ(m->shininess, 0.0f);
}

TEST(Materials, UnknownNamesAreRejected) {
    EXPECT_FALSE(findMaterial("Chrome").has_value()); // names are exact, lower case
    EXPECT_FALSE(findMaterial("plastic").has_value());
    EXPECT_FALSE(findMaterial("").has_value());
    EXPECT_FALSE(findMaterial("chrome ").has_value());
}

} // namespace
} // namespace facet
