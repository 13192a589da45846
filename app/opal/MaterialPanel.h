#pragma once
// The material: a slider and a number for each optical parameter of the layer model, bounded by
// the measured intervals of the paper's Table 1 (scene/MaterialControls.h; the tooltip gives the
// interval and its source), the enamel's scattering model, the saliva coat, presets and reset.
// Every move is live: the panel asks for the change, the scene editor makes it (undoably), and
// the panel is told what the material now is. Under the controls, the translucency parameter of
// 1 mm slabs of the enamel and the dentine (optics/TranslucencyParameter.h), the figure a
// technician knows, worked out on a worker after each change, beside what human teeth measure.

#include "opal/scene/Material.h"

#include <QFutureWatcher>
#include <QWidget>

#include <optional>
#include <utility>

#include <vector>

class QComboBox;
class QLabel;
class QCheckBox;
class QDoubleSpinBox;
class QSlider;

namespace opal::gui {

class MaterialPanel : public QWidget {
    Q_OBJECT
public:
    explicit MaterialPanel(QWidget* parent = nullptr);

    // Shows the material (without asking for a change).
    void showMaterial(const Material& material);

    // For tests and scripting: the slider of control `index` of materialControls().
    QSlider& slider(std::size_t index) { return *rows_[index].slider; }
    QComboBox& presets() { return *presets_; }
    QLabel& translucency() { return *translucency_; }
    // True while the translucency shown is not yet that of the material shown.
    bool translucencyPending() const { return tp_measuring_.has_value() || tp_next_.has_value(); }

signals:
    // `merge_key`: changes with the same key in a row are one undo step (a slider being dragged).
    void materialEdited(const opal::Material& material, const QString& text, int merge_key);
    void presetChosen(int index);  // of materialPresets()

private:
    struct Row {
        QSlider* slider;
        QDoubleSpinBox* number;
    };
    void edit(std::size_t control, double value);
    // Works out the translucency of `material` on a worker; one at a time, the latest asked for
    // next.
    void measureTranslucency(const Material& material);

    Material shown_;
    // Bumped when a slider is let go or a number is entered: the next change is a new undo step.
    int gesture_ = 0;
    std::vector<Row> rows_;
    QComboBox* presets_ = nullptr;
    QComboBox* enamel_model_ = nullptr;
    QCheckBox* saliva_ = nullptr;
    QLabel* translucency_ = nullptr;
    QFutureWatcher<std::pair<double, double>> tp_watcher_;  // enamel, dentine
    std::optional<Material> tp_measuring_, tp_next_;
    std::optional<Material> tp_shown_;  // whose translucency the label shows
};

}  // namespace opal::gui
