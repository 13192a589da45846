#include "ToothPanel.h"

#include "opal/layers/EnamelThickness.h"
#include "opal/mesh/MeshGeometry.h"
#include "opal/scene/ScanSize.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace opal::gui {

namespace {
QString text(std::string_view s) { return QString::fromUtf8(s.data(), qsizetype(s.size())); }
}  // namespace

ToothPanel::ToothPanel(std::vector<std::string> dentine_methods, QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    list_ = new QListWidget(this);
    list_->setMaximumHeight(180);
    layout->addWidget(list_);
    size_ = new QLabel(this);
    size_->setWordWrap(true);
    scale_ = new QDoubleSpinBox(this);
    scale_->setRange(0.0001, 10000.0);
    scale_->setDecimals(4);
    scale_->setValue(1.0);
    scale_->setPrefix("× ");
    scale_->setToolTip("Multiply every coordinate by this factor: 0.1 for a file ten times too large, 1000 for metres, "
                       "25.4 for inches");
    apply_scale_ = new QPushButton("Scale", this);
    apply_scale_->setToolTip("Scale every surface about the origin (undoable)");
    auto* scale_row = new QHBoxLayout;
    scale_row->addWidget(scale_, 1);
    scale_row->addWidget(apply_scale_);
    layout->addWidget(size_);
    layout->addLayout(scale_row);
    connect(apply_scale_, &QPushButton::clicked, this, [this] {
        if (!teeth_.empty() && scale_->value() != 1.0) emit scaleRequested(scale_->value());
    });
    details_ = new QWidget(this);
    auto* form = new QFormLayout(details_);
    layout->addWidget(details_);
    layout->addStretch(1);

    role_ = new QComboBox(details_);
    role_->addItem("Tooth", int(SurfaceRole::Tooth));
    role_->addItem("Gingiva", int(SurfaceRole::Gingiva));
    role_->addItem("Cast base", int(SurfaceRole::CastBase));
    role_->setToolTip("In a merged scan: a tooth gets enamel and dentine; gingiva and a stone model's base get plain "
                      "materials of their own and no dentine");
    type_ = new QComboBox(details_);
    for (ToothType t : {ToothType::Incisor, ToothType::Canine, ToothType::Premolar, ToothType::Molar})
        type_->addItem(text(toString(t)), int(t));
    type_->setToolTip("Chooses the enamel thickness range of eq. 5 (a new type sets that type's range)");
    jaw_ = new QComboBox(details_);
    for (Jaw j : {Jaw::Upper, Jaw::Lower}) jaw_->addItem(text(toString(j)), int(j));
    jaw_->setToolTip("Chooses the reference direction of the thickness interpolation (§2.3)");
    t_min_ = new QDoubleSpinBox(details_);
    t_max_ = new QDoubleSpinBox(details_);
    for (QDoubleSpinBox* box : {t_min_, t_max_}) {
        box->setRange(0.05, 5.0);
        box->setDecimals(2);
        box->setSingleStep(0.05);
        box->setSuffix(" mm");
        box->setKeyboardTracking(false);
    }
    t_min_->setToolTip("Enamel thickness at the cervical end (t_min of eq. 5)");
    t_max_->setToolTip("Enamel thickness at the occlusal or incisal end (t_max of eq. 5)");
    dentine_ = new QComboBox(details_);
    for (const std::string& method : dentine_methods) dentine_->addItem(QString::fromStdString(method));
    dentine_->setToolTip("robust: stays inside the enamel on concave teeth; scaling: the paper's eqs. 6–8");
    axis_ = new QLabel(details_);
    axis_->setWordWrap(true);
    flip_ = new QPushButton("Flip", details_);
    flip_->setToolTip("The occlusal end is the other one");
    auto_axis_ = new QPushButton("Auto", details_);
    auto_axis_->setToolTip("Estimate the height axis from the tooth's shape again");
    auto* axis_row = new QHBoxLayout;
    axis_row->addWidget(axis_, 1);
    axis_row->addWidget(flip_);
    axis_row->addWidget(auto_axis_);
    form->addRow("Surface", role_);
    form->addRow("Type", type_);
    form->addRow("Jaw", jaw_);
    form->addRow("t_min", t_min_);
    form->addRow("t_max", t_max_);
    form->addRow("Dentine", dentine_);
    form->addRow("Height axis", axis_row);

    connect(list_, &QListWidget::currentRowChanged, this, [this](int row) {
        showDetails();
        emit selectionChanged(row);
    });
    connect(role_, &QComboBox::currentIndexChanged, this, [this] {
        const auto role = static_cast<SurfaceRole>(role_->currentData().toInt());
        edit("Surface role", [role](Tooth& t) { t.setRole(role); });
    });
    connect(type_, &QComboBox::currentIndexChanged, this, [this] {
        const auto type = static_cast<ToothType>(type_->currentData().toInt());
        edit("Tooth type", [type](Tooth& t) {
            t.setType(type);
            t.setEnamelThickness(layers::defaultEnamelThickness(type));
        });
    });
    connect(jaw_, &QComboBox::currentIndexChanged, this, [this] {
        const auto jaw = static_cast<Jaw>(jaw_->currentData().toInt());
        edit("Jaw", [jaw](Tooth& t) { t.setJaw(jaw); });
    });
    connect(t_min_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        edit("Enamel t_min", [v](Tooth& t) { t.setEnamelThickness({v, std::max(v, t.enamelThickness().t_max_mm)}); });
    });
    connect(t_max_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        edit("Enamel t_max", [v](Tooth& t) { t.setEnamelThickness({std::min(v, t.enamelThickness().t_min_mm), v}); });
    });
    connect(dentine_, &QComboBox::currentIndexChanged, this, [this] {
        const std::string method = dentine_->currentText().toStdString();
        edit("Dentine method", [method](Tooth& t) { t.setDentineMethod(method); });
    });
    connect(flip_, &QPushButton::clicked, this, [this] {
        if (currentTooth() >= 0) emit flipRequested(currentTooth());
    });
    connect(auto_axis_, &QPushButton::clicked, this, [this] { edit("Automatic height axis", [](Tooth& t) { t.resetHeightAxis(); }); });
    showDetails();
}

int ToothPanel::currentTooth() const {
    const int row = list_->currentRow();
    return row >= 0 && std::size_t(row) < teeth_.size() ? row : -1;
}

void ToothPanel::selectTooth(int index) { list_->setCurrentRow(index); }

void ToothPanel::showTeeth(const std::vector<Tooth>& teeth) {
    const int row = std::max(list_->currentRow(), 0);
    teeth_ = teeth;
    const QSignalBlocker block(list_);
    list_->clear();
    const QLocale locale;
    for (const Tooth& tooth : teeth_)
        list_->addItem(QString("%1\n%2, %3 jaw, %4 triangles")
                           .arg(QString::fromStdString(tooth.name()))
                           .arg(tooth.isTooth() ? text(toString(tooth.type())) : text(toString(tooth.role())))
                           .arg(text(toString(tooth.jaw())))
                           .arg(locale.toString(static_cast<qulonglong>(tooth.triangleCount()))));
    if (!teeth_.empty()) list_->setCurrentRow(std::min<int>(row, int(teeth_.size()) - 1));
    showDetails();
    showSize();
}

void ToothPanel::showSize() {
    std::vector<const ToothMesh*> surfaces;
    for (const Tooth& tooth : teeth_) surfaces.push_back(&tooth.enamel());
    const ScanSize size = checkScanSize(surfaces);
    const bool any = !teeth_.empty();
    scale_->setEnabled(any);
    apply_scale_->setEnabled(any);
    if (!any) {
        size_->clear();
        return;
    }
    Aabb all;
    for (const Tooth& tooth : teeth_) all.extend(tooth.bounds());
    const glm::dvec3 extent = all.extent();
    const QString dimensions =
        QString("Size %1 × %2 × %3 mm").arg(extent.x, 0, 'f', 1).arg(extent.y, 0, 'f', 1).arg(extent.z, 0, 'f', 1);
    if (size.plausible) {
        size_->setTextFormat(Qt::PlainText);
        size_->setText(dimensions);
    } else {
        size_->setTextFormat(Qt::RichText);
        size_->setText(dimensions + "<br><b>" + QString::fromStdString(size.problem).toHtmlEscaped() + "</b>");
    }
    scale_->setValue(size.plausible ? 1.0 : size.suggested_scale);
}

void ToothPanel::showDetails() {
    const int index = currentTooth();
    details_->setEnabled(index >= 0);
    if (index < 0) return;
    const Tooth& tooth = teeth_[std::size_t(index)];
    const QSignalBlocker b0(role_), b1(type_), b2(jaw_), b3(t_min_), b4(t_max_), b5(dentine_);
    role_->setCurrentIndex(role_->findData(int(tooth.role())));
    for (QWidget* layered : {static_cast<QWidget*>(type_), static_cast<QWidget*>(t_min_), static_cast<QWidget*>(t_max_),
                             static_cast<QWidget*>(dentine_)})
        layered->setEnabled(tooth.isTooth());
    type_->setCurrentIndex(type_->findData(int(tooth.type())));
    jaw_->setCurrentIndex(jaw_->findData(int(tooth.jaw())));
    t_min_->setValue(tooth.enamelThickness().t_min_mm);
    t_max_->setValue(tooth.enamelThickness().t_max_mm);
    dentine_->setCurrentIndex(dentine_->findText(QString::fromStdString(tooth.dentineMethod())));
    const glm::dvec3& a = tooth.heightAxis();
    axis_->setText(QString("(%1, %2, %3)\n%4")
                       .arg(a.x, 0, 'f', 2)
                       .arg(a.y, 0, 'f', 2)
                       .arg(a.z, 0, 'f', 2)
                       .arg(tooth.heightAxisOverridden() ? "set by hand" : "estimated"));
}

void ToothPanel::edit(const QString& what, const std::function<void(Tooth&)>& change) {
    const int index = currentTooth();
    if (index < 0) return;
    Tooth edited = teeth_[std::size_t(index)];
    change(edited);
    emit toothEdited(index, edited, what);
}

}  // namespace opal::gui
