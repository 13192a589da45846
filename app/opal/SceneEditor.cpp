#include "SceneEditor.h"

#include <QUndoCommand>

namespace opal::gui {

namespace {

class MaterialCommand : public QUndoCommand {
public:
    MaterialCommand(SceneEditor& editor, Material before, Material after, const QString& text, int merge_key)
        : QUndoCommand(text), editor_(editor), before_(std::move(before)), after_(std::move(after)), key_(merge_key) {}
    void undo() override { editor_.applyMaterial(before_); }
    void redo() override { editor_.applyMaterial(after_); }
    int id() const override { return key_ < 0 ? -1 : 1000 + key_; }
    bool mergeWith(const QUndoCommand* other) override {
        if (other->id() != id()) return false;
        after_ = static_cast<const MaterialCommand*>(other)->after_;
        return true;
    }

private:
    SceneEditor& editor_;
    Material before_, after_;
    int key_;
};

class TeethCommand : public QUndoCommand {
public:
    TeethCommand(SceneEditor& editor, std::vector<Tooth> before, std::vector<Tooth> after, const QString& text)
        : QUndoCommand(text), editor_(editor), before_(std::move(before)), after_(std::move(after)) {}
    void undo() override { editor_.applyTeeth(before_); }
    void redo() override { editor_.applyTeeth(after_); }

private:
    SceneEditor& editor_;
    std::vector<Tooth> before_, after_;
};

}  // namespace

SceneEditor::SceneEditor(Scene& scene, QObject* parent) : QObject(parent), scene_(scene) { stack_.setUndoLimit(200); }

void SceneEditor::setMaterial(const Material& material, const QString& text, int merge_key) {
    if (material == scene_.material) return;
    stack_.push(new MaterialCommand(*this, scene_.material, material, text, merge_key));
}

void SceneEditor::setTeeth(std::vector<Tooth> teeth, const QString& text) {
    stack_.push(new TeethCommand(*this, scene_.teeth, std::move(teeth), text));
}

void SceneEditor::recordTeethEdit(std::vector<Tooth> before, const QString& text) {
    // push() runs redo(), which sets the teeth they already are.
    stack_.push(new TeethCommand(*this, std::move(before), scene_.teeth, text));
}

void SceneEditor::applyMaterial(const Material& material) {
    scene_.material = material;
    emit changed(SceneChange::Material);
}

void SceneEditor::applyTeeth(const std::vector<Tooth>& teeth) {
    scene_.teeth = teeth;
    emit changed(SceneChange::Teeth);
}

}  // namespace opal::gui
