// scene_render.h: a render of a loaded scene, between the ABI's validated call and the
// levels: the lights derived for the scene, the occluders the level reads, each light's masks
// (data-casts, data-receives, the host's exclusions) and their sets per channel where they are
// tinted, and the art lit at its tops. The ABI validates and converts a call into
// these, and delivers what they produce into the host's buffers.
#pragma once

#include <cstdint>
#include <vector>

#include "render/light_set.h"
#include "render/scene_caches.h"

namespace dlls {

struct RenderLights {
    std::vector<SetLight> lights;
    RgbFactor ambient{0.2, 0.2, 0.2};
    // Per light: the object indices excluded by the host (no_shadow_ids, no_light_ids).
    std::vector<std::vector<bool>> noShadow, noLight;
};

// Derives a light for `scene`: gel_height 0 becomes 1.5 x the tallest object top; an object
// reaching the gel is an error naming it.
Light deriveForScene(const LightParams &params, const Scene &scene);

// in.occluders (and in.coarseOccluders where the level reads the coarse grid) for a render of
// in.window on in.grid: with sub-pixel outlines where exact segment tests run (final,
// reference, progressive refinement, the art's lit tops).
void attachOccluders(RenderInputs &in, const SceneCaches &caches, Quality level, bool progressive,
                     bool litArt, WorkCounters &work);

// Each light's own objects and unlit coverage, from the scene's data-casts / data-receives
// and the host's exclusions; then, for each light whose objects are tinted, those objects
// transmitting each channel alone (its hard-shadow passes run per channel). Sets come from
// `caches`, so an accumulator sees the same sets pass after pass.
void prepareLights(RenderLights &lights, const SceneCaches &caches, const RenderInputs &in);

// The lit art (the art's objects lit at their own tops by the lights each receives) composited
// over E (in.window, tight rows): linear RGBA, tight. lightMap: the light alone instead, as
// the art would be lit were it white (CompositeOptions::lightMap).
std::vector<float> compositeLitArt(const SceneCaches &caches, const RenderLights &lights,
                                   const RenderInputs &in, Quality level, const float *e,
                                   WorkCounters &work, bool lightMap = false);
// The design unlit (the flat art over the white canvas, the raised art over it), as librsvg
// draws it: linear RGBA, tight. (What a light map for an sRGB multiply is divided by.)
std::vector<float> compositeDesign(const SceneCaches &caches, const RenderInputs &in,
                                   const float *e, WorkCounters &work);

}  // namespace dlls
