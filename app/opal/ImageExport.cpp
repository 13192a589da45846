#include "ImageExport.h"

#include "opal/io/Image.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>

#include <glm/geometric.hpp>
#include <glm/gtx/rotate_vector.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace opal::gui {

namespace {
std::string lowerExtension(const std::filesystem::path& file) {
    std::string extension = file.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return extension;
}

Status checkFormat(const std::filesystem::path& file, const ImageExportSettings& settings) {
    const std::string extension = lowerExtension(file);
    const bool known = extension == ".png" || extension == ".jpg" || extension == ".jpeg" || extension == ".tif" ||
                       extension == ".tiff" || extension == ".exr";
    if (!known) return makeError(file.string() + ": choose .png, .jpg, .tif or .exr");
    if (settings.transparent_background && (extension == ".jpg" || extension == ".jpeg"))
        return makeError(file.string() + ": JPEG has no transparency; choose PNG, TIFF or EXR for a transparent background");
    if (settings.width < 16 || settings.height < 16 || settings.width > 16384 || settings.height > 16384)
        return makeError(file.string() + ": the size must be between 16 and 16384 pixels a side");
    return Status::success();
}
}  // namespace

Status exportImage(Viewport& viewport, const std::filesystem::path& file, const ImageExportSettings& settings) {
    if (const Status format = checkFormat(file, settings); !format) return format;
    FrameSettings frame = viewport.frameSettings();
    frame.transparent_background = settings.transparent_background;
    auto image = viewport.renderImage(settings.width, settings.height, frame, isFloatImageFormat(file));
    if (!image) return makeError(file.string() + ": " + image.error());
    if (!settings.transparent_background) {
        // Opaque: drop the alpha channel, which is all ones.
        std::vector<float> rgb;
        rgb.reserve(image->pixels.size() / 4 * 3);
        for (std::size_t i = 0; i < image->pixels.size(); i += 4) rgb.insert(rgb.end(), &image->pixels[i], &image->pixels[i + 3]);
        image->pixels = std::move(rgb);
        image->channels = 3;
    }
    return writeImage(file, *image);
}

Result<std::vector<std::filesystem::path>> exportTurntable(Viewport& viewport, Camera& camera, const std::filesystem::path& file,
                                                           const ImageExportSettings& settings) {
    if (const Status format = checkFormat(file, settings); !format) return makeError(format.error());
    const int frames = std::max(settings.turntable_frames, 1);
    const Camera start = camera;
    std::vector<std::filesystem::path> written;
    for (int i = 0; i < frames; ++i) {
        // Each frame from the start, so that rounding does not build up over the turn.
        const double angle = 2.0 * M_PI * i / frames;
        const glm::dvec3 offset = glm::rotate(start.eye() - start.target(), angle, start.up());
        camera.lookAt(start.target() + offset, start.target(), start.up());
        char number[16];
        std::snprintf(number, sizeof number, "_%04d", i + 1);
        const std::filesystem::path frame_file =
            file.parent_path() / (file.stem().string() + number + file.extension().string());
        const Status status = exportImage(viewport, frame_file, settings);
        if (!status) {
            camera = start;
            return makeError(status.error());
        }
        written.push_back(frame_file);
    }
    camera = start;
    viewport.update();
    return written;
}

ImageExportDialog::ImageExportDialog(const QString& suggested_file, QWidget* parent) : QDialog(parent) {
    setWindowTitle("Export image");
    auto* form = new QFormLayout(this);
    file_ = new QLineEdit(suggested_file, this);
    auto* browse = new QPushButton("…", this);
    auto* file_row = new QHBoxLayout;
    file_row->addWidget(file_, 1);
    file_row->addWidget(browse);
    form->addRow("File", file_row);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, "Export image", file_->text(),
                                                          "PNG (*.png);;JPEG (*.jpg);;TIFF (*.tif);;OpenEXR, scene-linear (*.exr)");
        if (!path.isEmpty()) file_->setText(path);
    });
    width_ = new QSpinBox(this);
    height_ = new QSpinBox(this);
    for (QSpinBox* box : {width_, height_}) {
        box->setRange(16, 16384);
        box->setSuffix(" px");
    }
    width_->setValue(1920);
    height_->setValue(1080);
    form->addRow("Width", width_);
    form->addRow("Height", height_);
    transparent_ = new QCheckBox("Transparent background (PNG, TIFF, EXR)", this);
    form->addRow(transparent_);
    turntable_ = new QCheckBox("Turntable: a sequence going once round", this);
    frames_ = new QSpinBox(this);
    frames_->setRange(2, 3600);
    frames_->setValue(72);
    frames_->setSuffix(" frames");
    frames_->setEnabled(false);
    connect(turntable_, &QCheckBox::toggled, frames_, &QWidget::setEnabled);
    form->addRow(turntable_, frames_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    form->addRow(buttons);
}

QString ImageExportDialog::file() const { return file_->text(); }

ImageExportSettings ImageExportDialog::settings() const {
    return {width_->value(), height_->value(), transparent_->isChecked(), turntable_->isChecked() ? frames_->value() : 0};
}

}  // namespace opal::gui
