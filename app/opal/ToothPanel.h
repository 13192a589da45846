#pragma once
// The teeth: a list, and for the tooth selected its type and jaw (which choose eq. 5's thickness
// range and reference direction), its enamel thickness range, how its dentine is made, and its
// height axis (estimated, turned over, or given). The panel asks for a change; the window makes
// it through the scene editor, so that it can be undone. Under the list, the scan's size, with a
// warning and the likely factor where no tooth or arch has that size (a file in another unit).

#include "opal/scene/Tooth.h"

#include <QWidget>

#include <string>
#include <vector>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QPushButton;

namespace opal::gui {

class ToothPanel : public QWidget {
    Q_OBJECT
public:
    ToothPanel(std::vector<std::string> dentine_methods, QWidget* parent = nullptr);

    void showTeeth(const std::vector<Tooth>& teeth);
    int currentTooth() const;  // -1 when there is none
    void selectTooth(int index);
    QListWidget& list() { return *list_; }

signals:
    void toothEdited(int index, const opal::Tooth& edited, const QString& text);
    void flipRequested(int index);
    void selectionChanged(int index);
    // Every surface multiplied by `factor` about the origin (the window does it, undoably).
    void scaleRequested(double factor);

private:
    void showDetails();
    void showSize();
    void edit(const QString& text, const std::function<void(Tooth&)>& change);

    std::vector<Tooth> teeth_;
    QListWidget* list_ = nullptr;
    QWidget* details_ = nullptr;
    QComboBox* role_ = nullptr;
    QComboBox* type_ = nullptr;
    QComboBox* jaw_ = nullptr;
    QDoubleSpinBox* t_min_ = nullptr;
    QDoubleSpinBox* t_max_ = nullptr;
    QComboBox* dentine_ = nullptr;
    QLabel* axis_ = nullptr;
    QPushButton* flip_ = nullptr;
    QPushButton* auto_axis_ = nullptr;
    QLabel* size_ = nullptr;
    QDoubleSpinBox* scale_ = nullptr;
    QPushButton* apply_scale_ = nullptr;

public:
    // For tests: the size note, the factor and its Apply.
    QLabel& sizeNote() { return *size_; }
    QDoubleSpinBox& scaleFactor() { return *scale_; }
    QPushButton& applyScale() { return *apply_scale_; }
};

}  // namespace opal::gui
