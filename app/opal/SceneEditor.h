#pragma once
// Every change the technician makes to the scene goes through here, as a command on a
// QUndoStack, so that each one can be undone and redone: material settings, tooth settings,
// sculpt strokes and gizmo moves. A command holds the scene's state before and after; the
// meshes in it are shared and immutable, so a stroke's history costs two pointers per tooth,
// and undoing one gives back the very mesh (and dentine) there was.

#include "opal/scene/Scene.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <vector>

namespace opal::gui {

enum class SceneChange { Material = 1, Teeth };

class SceneEditor : public QObject {
    Q_OBJECT
public:
    SceneEditor(Scene& scene, QObject* parent = nullptr);

    QUndoStack& undoStack() { return stack_; }
    const Scene& scene() const { return scene_; }

    // Consecutive changes with the same merge key (one slider being dragged) become one step.
    void setMaterial(const Material& material, const QString& text, int merge_key = -1);
    // The teeth as they are to be: undo gives back the teeth there are now.
    void setTeeth(std::vector<Tooth> teeth, const QString& text);
    // For edits that changed the scene as they went (a sculpt stroke): records them as one step
    // from `before` to the teeth the scene has now.
    void recordTeethEdit(std::vector<Tooth> before, const QString& text);
    // A new scene (a scan or a session opened): there is nothing to undo into.
    void resetHistory() { stack_.clear(); }

    // Used by the commands.
    void applyMaterial(const Material& material);
    void applyTeeth(const std::vector<Tooth>& teeth);

signals:
    void changed(opal::gui::SceneChange change);

private:
    Scene& scene_;
    QUndoStack stack_;
};

}  // namespace opal::gui
