// interfaces.h: the function tables the plugin hands out, one per interface id.
#pragma once

#include <dlls/dlls.h>

namespace dlls::abi {

const dlls_core_v1 &coreInterfaceV1();
const dlls_light_v1 &lightInterfaceV1();
const dlls_light_fields_v1 &lightFieldsInterfaceV1();
const dlls_scene_v1 &sceneInterfaceV1();
const dlls_gel_v1 &gelInterfaceV1();
const dlls_gel_v2 &gelInterfaceV2();
const dlls_gel_v3 &gelInterfaceV3();
const dlls_render_v1 &renderInterfaceV1();
const dlls_progressive_v1 &progressiveInterfaceV1();
const dlls_render_v2 &renderInterfaceV2();
const dlls_progressive_v2 &progressiveInterfaceV2();
const dlls_image_io_v1 &imageIoInterfaceV1();
const dlls_image_io_v2 &imageIoInterfaceV2();
const dlls_image_stream_v1 &imageStreamInterfaceV1();
const dlls_edit_v1 &editInterfaceV1();
const dlls_edit_v2 &editInterfaceV2();
const dlls_document_v1 &documentInterfaceV1();
const dlls_document_v2 &documentInterfaceV2();
const dlls_document_v3 &documentInterfaceV3();

}  // namespace dlls::abi
