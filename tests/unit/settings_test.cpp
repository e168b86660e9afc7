#include "core/error.hpp"
#include "pipeline/pass.hpp"

#include <gtest/gtest.h>

using glint::InputError;

TEST(Settings, EveryOptionalPassHasAnOnOffKeyNamedAfterIt) {
    const glint::Settings settings = glint::defaultSettings();
    int optional = 0;
    for (const auto& pass : glint::passRegistry()) {
        if (pass.optional) {
            EXPECT_TRUE(settings.getBool(pass.name)) << pass.name;
            ++optional;
        } else {
            EXPECT_THROW(settings.get(pass.name), InputError) << pass.name << " is not optional";
        }
    }
    EXPECT_GE(optional, 3) << "shadows, ao and taa at least";
    for (const char* name : {"shadows", "ao", "taa"})
        EXPECT_TRUE(settings.getBool(name)) << name;
}

TEST(Settings, ChoicesParseByNameAndListTheAlternatives) {
    glint::Settings settings = glint::defaultSettings();
    EXPECT_EQ(settings.getChoice("shadows.mode"), "raytrace");
    settings.assign("shadows.mode=raster");
    EXPECT_EQ(settings.getChoice("shadows.mode"), "raster");
    EXPECT_EQ(settings.toJson()["shadows.mode"], "raster");
    try {
        settings.assign("shadows.mode=magic");
        FAIL() << "an unknown choice must be rejected";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("raytrace|raster"), std::string::npos) << e.what();
    }
    EXPECT_EQ(settings.getChoice("shadows.mode"), "raster") << "a rejected value must not stick";
}

TEST(Settings, AssignParsesTypedValues) {
    glint::Settings settings = glint::defaultSettings();
    settings.assign("sky=0");
    settings.assign("camera.fov=45.5");
    EXPECT_FALSE(settings.getBool("sky"));
    EXPECT_FLOAT_EQ(settings.getFloat("camera.fov"), 45.5f);
    EXPECT_EQ(settings.toJson()["sky"], false);
}

TEST(Settings, RejectsUnknownKeysBadValuesAndRanges) {
    glint::Settings settings = glint::defaultSettings();
    auto message = [&](const std::string& assignment) {
        try {
            settings.assign(assignment);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_NE(message("no.such.key=1").find("unknown setting 'no.such.key'"), std::string::npos);
    EXPECT_NE(message("sky=maybe").find("not a bool"), std::string::npos);
    EXPECT_NE(message("sky=2").find("out of range"), std::string::npos);
    EXPECT_NE(message("camera.fov=500").find("out of range"), std::string::npos);
    EXPECT_NE(message("camera.fov").find("expected key=value"), std::string::npos);
    EXPECT_FLOAT_EQ(settings.getFloat("camera.fov"), 60.0f) << "a rejected value must not stick";
}
