// light_fields_api.cpp: "dlls.light_fields/1": the rows of light/light_fields.def, described.
#include "abi/guard.h"
#include "abi/interfaces.h"
#include "light/light_fields.h"

namespace dlls::abi {
namespace {

dlls_light_field_info infoToC(const LightField &field) {
    const FieldBounds bounds = boundsOf(field.domain);
    dlls_light_field_info c{};
    c.struct_size = sizeof c;
    c.flags = (bounds.minimumExclusive ? uint32_t{DLLS_FIELD_MIN_EXCLUSIVE} : 0u) |
              (bounds.maximumExclusive ? uint32_t{DLLS_FIELD_MAX_EXCLUSIVE} : 0u) |
              (bounds.zeroIsAutomatic ? uint32_t{DLLS_FIELD_ZERO_IS_AUTOMATIC} : 0u) |
              (field.domain == FieldDomain::Normalization ? uint32_t{DLLS_FIELD_CHOICE} : 0u) |
              (field.inFrozenParams ? uint32_t{DLLS_FIELD_IN_PARAMS} : 0u) |
              (field.forms != JsonForms::Set ? uint32_t{DLLS_FIELD_JSON_SINGLE} : 0u) |
              (field.forms != JsonForms::Single ? uint32_t{DLLS_FIELD_JSON_SET} : 0u);
    c.name = field.name;
    c.unit = field.unit;
    c.domain = domainText(field.domain);
    c.summary = field.summary;
    c.json_key = field.jsonKey;
    c.choices = field.domain == FieldDomain::Normalization ? normalizationChoices() : "";
    c.json_index = field.jsonIndex;
    c.minimum = bounds.minimum;
    c.maximum = bounds.maximum;
    c.default_value = field.defaultValue;
    return c;
}

dlls_result DLLS_ABI count(dlls_instance inst, uint32_t *out) {
    return guarded(inst, [&](dlls_instance_t &) {
        requirePointer(out, "count");
        *out = uint32_t(lightFields().size());
    });
}

dlls_result DLLS_ABI info(dlls_instance inst, uint32_t index, dlls_light_field_info *out) {
    return guarded(inst, [&](dlls_instance_t &) {
        checkVersionedOutput(out, "out");
        const auto fields = lightFields();
        if (index >= fields.size())
            throwInvalid("index " + std::to_string(index) + " is not a light field (there are " +
                         std::to_string(fields.size()) + ")");
        writeVersionedOutput(out, infoToC(fields[index]));
    });
}

}  // namespace

const dlls_light_fields_v1 &lightFieldsInterfaceV1() {
    static const dlls_light_fields_v1 table = {count, info};
    return table;
}

}  // namespace dlls::abi
