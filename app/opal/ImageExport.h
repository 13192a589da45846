#pragma once
// Images for the patient and the lab: the scene rendered again off screen at a chosen size, to
// PNG, JPEG or TIFF (display code values, through the display transform shown) or EXR
// (scene-linear radiance, for compositing), with the background transparent if asked; and a
// turntable, the camera going once round the teeth about its up axis, as numbered frames.

#include "Viewport.h"

#include "opal/util/Result.h"

#include <QDialog>

#include <filesystem>
#include <vector>

class QCheckBox;
class QLineEdit;
class QSpinBox;

namespace opal::gui {

struct ImageExportSettings {
    int width = 1920, height = 1080;
    bool transparent_background = false;
    int turntable_frames = 0;  // 0: one image
};

// Writes one image; the format follows the extension. The frame uses the viewport's settings
// (background, tone mapping) and the scene's camera.
Status exportImage(Viewport& viewport, const std::filesystem::path& file, const ImageExportSettings& settings);

// `frames` images NAME_0001.EXT, ... beside `file`, the camera turned by 360°/frames about its up
// axis through the target between them; the camera is as it was afterwards. Returns the files.
Result<std::vector<std::filesystem::path>> exportTurntable(Viewport& viewport, Camera& camera,
                                                           const std::filesystem::path& file,
                                                           const ImageExportSettings& settings);

class ImageExportDialog : public QDialog {
    Q_OBJECT
public:
    ImageExportDialog(const QString& suggested_file, QWidget* parent = nullptr);
    QString file() const;
    ImageExportSettings settings() const;

private:
    QLineEdit* file_ = nullptr;
    QSpinBox* width_ = nullptr;
    QSpinBox* height_ = nullptr;
    QCheckBox* transparent_ = nullptr;
    QCheckBox* turntable_ = nullptr;
    QSpinBox* frames_ = nullptr;
};

}  // namespace opal::gui
