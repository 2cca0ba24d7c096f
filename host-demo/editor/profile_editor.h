// profile_editor.h: the editor's control for raised objects' tops (data-profile). H over an
// object cycles its profile (flat, bevel, round, dome, plane), J varies it (a bevel's width,
// a plane's direction); the overlay outlines each profiled object with what shapes it (a
// bevel's inner edge, a plane's rise as an arrow, a dome's crown). The profiles ride on the
// scene as overrides until the document is saved, when they become its data-profile.
#pragma once

#include <cairo.h>
#include <dlls/dlls.h>

#include <map>
#include <string>
#include <vector>

namespace demo {

class ProfileEditor {
  public:
    // The scene's raised objects (as the plugin reports them).
    void setObjects(std::vector<dlls_object_info> objects);
    // The raised object under canvas point (x, y) (the last in document order whose ink bounds
    // hold it), or -1.
    int objectAt(double x, double y) const;
    // Object k's next profile (H), or its profile varied (J); returns the new profile text.
    std::string cycle(int k);
    std::string vary(int k);
    // The overrides for a scene load and for the save.
    std::vector<dlls_profile_override> overrides() const;
    bool changed() const { return !edits_.empty(); }
    void saved() { edits_.clear(); }  // the document now says what the edits did
    // Outlines each profiled object; `view` maps canvas to screen.
    void drawOverlay(cairo_t *cr, const dlls_affine &view) const;
    const std::string &profileOf(int k) const;

  private:
    std::vector<dlls_object_info> objects_;
    std::vector<std::string> profiles_;         // per object, what the scene now has
    std::map<std::string, std::string> edits_;  // by id: what the designer set
};

}  // namespace demo
