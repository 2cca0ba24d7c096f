// Through the ABI: "dlls.light_fields/1" describes the light's parameters truly. Yardsticks
// that share no code with the plugin's table: this file's own list of dlls_light_params
// members, params_default, validate, and the JSON the document interfaces write (parsed here).
#include <gtest/gtest.h>
#include <dlls/cpp/dlls.hpp>
#include <dlls/cpp/edit.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <string>

namespace {

using Member = std::function<double &(dlls_light_params &)>;

// Every member of dlls_light_params a designer sets, by its C name (struct_size and the
// normalization enum aside: normalization is checked as a choice below).
const std::map<std::string, Member> &frozenMembers() {
    static const std::map<std::string, Member> members = {
        {"texture_rect.x", [](dlls_light_params &p) -> double & { return p.texture_rect.x; }},
        {"texture_rect.y", [](dlls_light_params &p) -> double & { return p.texture_rect.y; }},
        {"texture_rect.width",
         [](dlls_light_params &p) -> double & { return p.texture_rect.width; }},
        {"texture_rect.height",
         [](dlls_light_params &p) -> double & { return p.texture_rect.height; }},
        {"shadow_dir.x", [](dlls_light_params &p) -> double & { return p.shadow_dir[0]; }},
        {"shadow_dir.y", [](dlls_light_params &p) -> double & { return p.shadow_dir[1]; }},
        {"alpha_s", [](dlls_light_params &p) -> double & { return p.alpha_s; }},
        {"blur_a", [](dlls_light_params &p) -> double & { return p.blur_a; }},
        {"blur_b", [](dlls_light_params &p) -> double & { return p.blur_b; }},
        {"blur_angle_deg", [](dlls_light_params &p) -> double & { return p.blur_angle_deg; }},
        {"alpha_e", [](dlls_light_params &p) -> double & { return p.alpha_e; }},
        {"gel_height", [](dlls_light_params &p) -> double & { return p.gel_height; }},
        {"intensity", [](dlls_light_params &p) -> double & { return p.intensity; }},
        {"ambient", [](dlls_light_params &p) -> double & { return p.ambient; }},
    };
    return members;
}

class LightFields : public ::testing::Test {
  protected:
    LightFields()
        : plugin_(DLLS_PLUGIN_PATH),
          instance_(plugin_),
          light_(instance_),
          rows_(dlls::LightFieldsApi(instance_).fields()) {}
    bool accepted(const dlls_light_params &p) const {
        return light_.table().validate(instance_.get(), &p) == DLLS_OK;
    }
    dlls::Plugin plugin_;
    dlls::Instance instance_;
    dlls::LightApi light_;
    std::vector<dlls_light_field_info> rows_;
};

TEST_F(LightFields, EveryMemberHasOneRowAndItsDefaultIsParamsDefault) {
    std::set<std::string> names;
    const dlls_light_params defaults = light_.defaults();
    for (const auto &row : rows_) {
        EXPECT_TRUE(names.insert(row.name).second) << row.name << " twice";
        EXPECT_EQ(row.struct_size, sizeof row);
        EXPECT_EQ(row.reserved, 0u);
        const std::string name = row.name;
        if (name == "normalization") {
            EXPECT_TRUE(row.flags & DLLS_FIELD_CHOICE);
            EXPECT_EQ(row.default_value, double(defaults.normalization));
            EXPECT_STREQ(row.choices, "exact|paper");
        } else if (name == "gel_rotation_deg") {
            EXPECT_FALSE(row.flags & DLLS_FIELD_IN_PARAMS) << "beside params, since 1.6";
            EXPECT_EQ(row.default_value, 0.0);
        } else {
            ASSERT_TRUE(frozenMembers().count(name)) << "a row for no member: " << name;
            EXPECT_TRUE(row.flags & DLLS_FIELD_IN_PARAMS) << name;
            dlls_light_params p = defaults;
            EXPECT_EQ(row.default_value, frozenMembers().at(name)(p)) << name;
        }
        EXPECT_GT(std::string(row.summary).size(), 10u) << name;
        EXPECT_FALSE(std::string(row.domain).empty()) << name;
    }
    for (const auto &[name, member] : frozenMembers())
        EXPECT_TRUE(names.count(name)) << "no row for " << name;
    EXPECT_EQ(rows_.size(), frozenMembers().size() + 2);  // + normalization, gel_rotation_deg

    dlls_light_field_info out{};
    out.struct_size = sizeof out;
    const dlls_light_fields_v1 &table = plugin_.require<dlls_light_fields_v1>(DLLS_LIGHT_FIELDS_ID);
    EXPECT_EQ(table.info(instance_.get(), uint32_t(rows_.size()), &out), DLLS_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(table.count(instance_.get(), nullptr), DLLS_ERR_NULL_POINTER);
}

// validate accepts a value exactly when it is finite and inside the published bounds.
TEST_F(LightFields, ValidateAcceptsExactlyThePublishedDomain) {
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const auto &row : rows_) {
        const std::string name = row.name;
        if (!frozenMembers().count(name)) continue;
        const Member &member = frozenMembers().at(name);
        const auto check = [&](double v, bool expected) {
            dlls_light_params p = light_.defaults();
            member(p) = v;
            EXPECT_EQ(accepted(p), expected) << name << " = " << v;
            if (!expected) {
                EXPECT_NE(instance_.lastError().find(name), std::string::npos)
                    << "the message names the field: " << instance_.lastError();
            }
        };
        check(nan, false);
        check(inf, false);
        check(-inf, false);
        if (std::isfinite(row.minimum)) {
            check(row.minimum, !(row.flags & DLLS_FIELD_MIN_EXCLUSIVE));
            const double below = std::nextafter(row.minimum, -inf);
            check(below, below == 0 && (row.flags & DLLS_FIELD_ZERO_IS_AUTOMATIC));
        }
        if (std::isfinite(row.maximum)) {
            check(row.maximum, !(row.flags & DLLS_FIELD_MAX_EXCLUSIVE));
            check(std::nextafter(row.maximum, inf), false);
        }
        if (row.flags & DLLS_FIELD_ZERO_IS_AUTOMATIC) {
            check(0, true);
            check(row.minimum / 2, false);
        }
        if (!std::isfinite(row.minimum) && !std::isfinite(row.maximum)) {
            check(-1e300, true);
            check(1e300, true);
        }
    }
    dlls_light_params p = light_.defaults();
    p.normalization = 2;
    EXPECT_FALSE(accepted(p));
    EXPECT_NE(instance_.lastError().find("normalization"), std::string::npos);
}

// Each row is where its JSON key says: a number, or element json_index of the key's array.
TEST_F(LightFields, TheJsonKeysHoldTheirRows) {
    const dlls::DocumentApi documents(instance_);
    dlls_light_params p = light_.defaults();
    std::map<std::string, double> values;
    int k = 0;
    for (const auto &row : rows_) {
        const std::string name = row.name;
        if (!frozenMembers().count(name)) continue;
        // A distinct value inside the domain.
        const double lo = std::isfinite(row.minimum) ? row.minimum : -100;
        const double hi = std::isfinite(row.maximum) ? std::min(row.maximum, 1000.0) : 100;
        values[name] = frozenMembers().at(name)(p) = lo + (hi - lo) * (k++ + 1) / 40.0;
    }
    p.normalization = DLLS_NORMALIZE_PAPER;
    const auto single = nlohmann::json::parse(documents.toJson(dlls::DocumentApi::stored(p, "")));

    dlls_stored_light_set set{};
    set.struct_size = sizeof set;
    set.count = 1;
    set.ambient[0] = set.ambient[1] = set.ambient[2] = 0.2;
    set.lights[0].struct_size = sizeof set.lights[0];
    set.lights[0].params = p;
    set.lights[0].gel_rotation_deg = 33.5;
    set.lights[0].color[0] = set.lights[0].color[1] = set.lights[0].color[2] = 1;
    const auto setJson = nlohmann::json::parse(documents.toJson(set));
    const nlohmann::json &entry = setJson.at("lights").at(0);

    for (const auto &row : rows_) {
        const std::string name = row.name;
        for (const bool inSet : {false, true}) {
            const nlohmann::json &j = inSet ? entry : single;
            const bool written = row.flags & (inSet ? DLLS_FIELD_JSON_SET : DLLS_FIELD_JSON_SINGLE);
            EXPECT_EQ(j.contains(row.json_key), written) << name << (inSet ? " (set)" : "");
            if (!written) continue;
            const nlohmann::json &v =
                row.json_index < 0 ? j.at(row.json_key) : j.at(row.json_key).at(row.json_index);
            if (name == "normalization")
                EXPECT_EQ(v, "paper");
            else if (name == "gel_rotation_deg")
                EXPECT_EQ(v.get<double>(), 33.5);
            else
                EXPECT_EQ(v.get<double>(), values.at(name)) << name;
        }
    }
}

}  // namespace
