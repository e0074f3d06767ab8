#include "widgets/panels/ParametersPanel.h"

#include "core/config/ParamRegistry.h"
#include "core/config/Presets.h"
#include "widgets/panels/CoreText.h"

#include <QAbstractSpinBox>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QStringList>
#include <QVBoxLayout>

#include <cmath>

namespace qnav {

namespace {
double boundFor(double v) {
    return std::isfinite(v) ? v : (v > 0 ? 1e9 : -1e9);
}

/// Digits after the point that show `value` whole, from the key's usual `decimals` up to 6 (a
/// value set elsewhere, 0.125 in a 2-decimal field, is shown as it is, not rounded).
int decimalsShowing(double value, int decimals) {
    for (int d = decimals; d < 6; ++d)
        if (std::abs(value * std::pow(10.0, d) - std::round(value * std::pow(10.0, d))) < 1e-9)
            return d;
    return 6;
}

/// A unit as the GUI writes it: " mm", " °", " °/s" (the CLI and the files say "deg").
QString unitSuffix(const ParamSpec& spec) {
    if (spec.unit.empty())
        return {};
    return QStringLiteral(" ") + unitText(spec.unit);
}

/// What values `spec` takes, in the user's language and number format (the core's rangeText()
/// says it in English for the CLI).
QString rangeText(const ParamSpec& spec) {
    const QLocale locale;
    const QString unit = unitSuffix(spec);
    const auto number = [&locale](double v) {
        return std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e15
                   ? locale.toString(static_cast<qlonglong>(v))
                   : locale.toString(v, 'g', 6);
    };
    switch (spec.kind) {
        case ParamSpec::Kind::Choice: {
            QStringList choices;
            for (const auto& c : spec.choices)
                choices << QString::fromStdString(c);
            return ParametersPanel::tr("one of %1").arg(choices.join(", "));
        }
        case ParamSpec::Kind::Boolean:
            return ParametersPanel::tr("on or off");
        case ParamSpec::Kind::Integer:
            if (std::isinf(spec.maximum))
                return ParametersPanel::tr("a whole number from %1").arg(number(spec.minimum));
            return ParametersPanel::tr("a whole number from %1 to %2%3")
                .arg(number(spec.minimum), number(spec.maximum), unit);
        case ParamSpec::Kind::Real:
            break;
    }
    const QString low = number(spec.minimum) + unit, high = number(spec.maximum) + unit;
    if (spec.minimumInclusive && spec.maximumInclusive)
        return ParametersPanel::tr("%1 to %2").arg(low, high);
    if (spec.minimumInclusive)
        return ParametersPanel::tr("from %1, below %2").arg(low, high);
    return spec.maximumInclusive ? ParametersPanel::tr("above %1, up to %2").arg(low, high)
                                 : ParametersPanel::tr("above %1, below %2").arg(low, high);
}

QString namesOf(const std::vector<const ParamSpec*>& keys) {
    QStringList names;
    for (const ParamSpec* spec : keys)
        names << coreText("Parameters", spec->displayName);
    return names.join(", ");
}
}  // namespace

ParametersPanel::ParametersPanel(QWidget* parent) : QWidget(parent) {
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(4, 4, 4, 4);

    auto* presetRow = new QHBoxLayout;
    presetRow->addWidget(new QLabel(tr("Preset:")));
    presetBox_ = new QComboBox;
    for (const auto& preset : presets()) {
        // The title in the user's language; the name (what --preset takes) is the item's data.
        presetBox_->addItem(coreText("Presets", preset.title), QString::fromStdString(preset.name));
        presetBox_->setItemData(presetBox_->count() - 1,
                                tr("%1 (<tt>%2</tt>)")
                                    .arg(coreText("Presets", preset.description).toHtmlEscaped(),
                                         QString::fromStdString(preset.name)),
                                Qt::ToolTipRole);
    }
    presetBox_->setPlaceholderText(tr("custom"));
    presetBox_->setToolTip(
        tr("Replace every parameter by a named set (defaults plus the preset's settings); "
           "\"custom\" when the parameters match no preset"));
    presetRow->addWidget(presetBox_, 1);
    auto* applyButton = new QPushButton(tr("Apply"));
    presetRow->addWidget(applyButton);
    outer->addLayout(presetRow);
    connect(applyButton, &QPushButton::clicked, this, [this] {
        if (presetBox_->currentIndex() >= 0)
            applyPreset(presetBox_->currentData().toString());
    });

    auto* legend = new QLabel(
        tr("%1 acts from the next episode   %2 acts after Reset learning")
            .arg(timingMark(ParamTiming::NextEpisode), timingMark(ParamTiming::AfterReset)));
    legend->setObjectName("timingLegend");
    legend->setWordWrap(true);
    outer->addWidget(legend);

    pendingBanner_ = new QWidget;
    pendingBanner_->setObjectName("pendingBanner");
    auto* bannerLayout = new QHBoxLayout(pendingBanner_);
    bannerLayout->setContentsMargins(6, 4, 6, 4);
    pendingLabel_ = new QLabel;
    pendingLabel_->setWordWrap(true);
    bannerLayout->addWidget(pendingLabel_, 1);
    auto* resetButton = new QPushButton(tr("Reset learning"));
    resetButton_ = resetButton;
    bannerLayout->addWidget(resetButton);
    pendingBanner_->setStyleSheet("background: #fff2c0; border-radius: 4px;");
    pendingBanner_->hide();
    outer->addWidget(pendingBanner_);
    connect(resetButton, &QPushButton::clicked, this, &ParametersPanel::resetLearningRequested);

    errorLabel_ = new QLabel;
    errorLabel_->setStyleSheet("color: #b00020;");
    errorLabel_->setWordWrap(true);
    errorLabel_->hide();
    outer->addWidget(errorLabel_);

    auto* scroll = new QScrollArea;
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto* inner = new QWidget;
    auto* innerLayout = new QVBoxLayout(inner);
    innerLayout->setContentsMargins(0, 0, 0, 0);
    std::map<std::string, QFormLayout*> groups;
    for (const auto& spec : parameterSpecs()) {
        if (!groups.count(spec.group)) {
            auto* box = new QGroupBox(coreText("Parameters", spec.group));
            auto* form = new QFormLayout(box);
            form->setLabelAlignment(Qt::AlignRight);
            form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
            innerLayout->addWidget(box);
            groups[spec.group] = form;
        }
        const QString name = coreText("Parameters", spec.displayName);
        QString labelText = name;
        if (spec.timing != ParamTiming::Now)
            labelText += " " + timingMark(spec.timing);
        auto* label = new QLabel(labelText);
        label->setObjectName(QString::fromStdString("label_" + spec.key));
        const QString tip =
            QStringLiteral("<b>%1</b> (<tt>%2</tt>)<br>%3<br>%4<br>%5")
                .arg(name.toHtmlEscaped(), QString::fromStdString(spec.key),
                     coreText("Parameters", spec.description).toHtmlEscaped(),
                     tr("Range: %1").arg(rangeText(spec)).toHtmlEscaped(),
                     tr("Acts %1.").arg(coreText("Parameters", timingText(spec.timing))));
        label->setToolTip(tip);
        const QString unit = unitSuffix(spec);
        QWidget* editor = nullptr;
        const std::string key = spec.key;
        switch (spec.kind) {
            case ParamSpec::Kind::Real: {
                auto* box = new QDoubleSpinBox;
                box->setDecimals(spec.decimals);
                box->setSuffix(unit);
                box->setRange(boundFor(spec.minimum), boundFor(spec.maximum));
                box->setSingleStep(spec.maximum <= 1.0 ? 0.05 : (spec.unit == "mm" ? 10 : 1));
                box->setKeyboardTracking(false);
                connect(box, &QDoubleSpinBox::valueChanged, this,
                        [this, key](double v) { applyText(key, QString::number(v, 'g', 12)); });
                editor = box;
                break;
            }
            case ParamSpec::Kind::Integer: {
                if (key == "seed") {
                    auto* line = new QLineEdit;
                    connect(line, &QLineEdit::editingFinished, this,
                            [this, key, line] { applyText(key, line->text()); });
                    editor = line;
                } else {
                    auto* box = new QSpinBox;
                    box->setSuffix(unit);
                    box->setRange(static_cast<int>(spec.minimum),
                                  static_cast<int>(std::min(spec.maximum, 2e9)));
                    box->setKeyboardTracking(false);
                    connect(box, &QSpinBox::valueChanged, this,
                            [this, key](int v) { applyText(key, QString::number(v)); });
                    editor = box;
                }
                break;
            }
            case ParamSpec::Kind::Choice: {
                auto* box = new QComboBox;
                for (const auto& c : spec.choices)
                    box->addItem(QString::fromStdString(c));
                connect(box, &QComboBox::currentTextChanged, this,
                        [this, key](const QString& t) { applyText(key, t); });
                editor = box;
                break;
            }
            case ParamSpec::Kind::Boolean: {
                auto* box = new QCheckBox;
                connect(box, &QCheckBox::toggled, this,
                        [this, key](bool on) { applyText(key, on ? "1" : "0"); });
                editor = box;
                break;
            }
        }
        editor->setToolTip(tip);
        editor->setObjectName(QString::fromStdString("param_" + key));
        if (qobject_cast<QAbstractSpinBox*>(editor) || qobject_cast<QLineEdit*>(editor))
            editor->installEventFilter(this);
        else
            editor->setFocusPolicy(Qt::TabFocus);  // a click does not take Space from the run
        editors_[key] = editor;
        groups[spec.group]->addRow(label, editor);
    }
    innerLayout->addStretch(1);
    scroll->setWidget(inner);
    outer->addWidget(scroll, 1);
    refreshEditors();
}

bool ParametersPanel::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() != QEvent::KeyPress)
        return QWidget::eventFilter(watched, event);
    auto* editor = qobject_cast<QWidget*>(watched);
    const int key = static_cast<QKeyEvent*>(event)->key();
    if (!editor || (key != Qt::Key_Return && key != Qt::Key_Enter && key != Qt::Key_Escape))
        return QWidget::eventFilter(watched, event);
    if (key == Qt::Key_Escape) {
        refreshEditors();  // the value the run has, not the half-typed one
        errorLabel_->hide();
    } else if (auto* spin = qobject_cast<QAbstractSpinBox*>(editor)) {
        spin->interpretText();  // commits the text (valueChanged) before the focus goes
    }
    editor->clearFocus();  // a line edit commits on losing the focus (editingFinished)
    return true;
}

QWidget* ParametersPanel::editorFor(const std::string& key) const {
    const auto it = editors_.find(key);
    return it == editors_.end() ? nullptr : it->second;
}

void ParametersPanel::setParams(const SimulationParams& params) {
    params_ = params;
    refreshEditors();
}

QString ParametersPanel::timingMark(ParamTiming timing) {
    switch (timing) {
        case ParamTiming::Now:
            return {};
        case ParamTiming::NextEpisode:
            return QString::fromUtf8(kNextEpisodeMark);
        case ParamTiming::AfterReset:
            return QString::fromUtf8(kResetMark);
    }
    return {};
}

void ParametersPanel::setPendingKeys(const std::vector<const ParamSpec*>& nextEpisode,
                                     const std::vector<const ParamSpec*>& afterReset) {
    QStringList lines;
    if (!nextEpisode.empty())
        lines << tr("%1 %2: from the next episode.")
                     .arg(timingMark(ParamTiming::NextEpisode), namesOf(nextEpisode));
    if (!afterReset.empty())
        lines << tr("%1 %2: after Reset learning.")
                     .arg(timingMark(ParamTiming::AfterReset), namesOf(afterReset));
    pendingLabel_->setText(lines.join("\n"));
    resetButton_->setVisible(!afterReset.empty());
    pendingBanner_->setVisible(!lines.isEmpty());
}

QString ParametersPanel::pendingText() const {
    return pendingBanner_->isHidden() ? QString() : pendingLabel_->text();
}

void ParametersPanel::refreshEditors() {
    refreshing_ = true;
    for (const auto& spec : parameterSpecs()) {
        QWidget* editor = editors_[spec.key];
        const QString value = QString::fromStdString(spec.get(params_));
        if (auto* d = qobject_cast<QDoubleSpinBox*>(editor)) {
            d->setDecimals(decimalsShowing(value.toDouble(), spec.decimals));
            d->setValue(value.toDouble());
        } else if (auto* i = qobject_cast<QSpinBox*>(editor))
            i->setValue(value.toInt());
        else if (auto* c = qobject_cast<QComboBox*>(editor))
            c->setCurrentText(value);
        else if (auto* b = qobject_cast<QCheckBox*>(editor))
            b->setChecked(value == "1");
        else if (auto* l = qobject_cast<QLineEdit*>(editor))
            l->setText(value);
        editor->setStyleSheet({});
    }
    showMatchingPreset();
    refreshing_ = false;
}

void ParametersPanel::applyText(const std::string& key, const QString& text) {
    if (refreshing_)
        return;
    auto next = setParameter(params_, key, text.trimmed().toStdString());
    if (!next.ok()) {
        editors_[key]->setStyleSheet("background: #ffd6d6;");
        errorLabel_->setText(QString::fromStdString(next.errorText()));
        errorLabel_->show();
        return;
    }
    editors_[key]->setStyleSheet({});
    errorLabel_->hide();
    params_ = *next;
    showMatchingPreset();
    emit paramsEdited(params_);
}

void ParametersPanel::showMatchingPreset() {
    // The preset whose settings give exactly these parameters (the seed and reward tables are
    // the run's own, as Apply keeps them), or none: "custom" rather than a name that is not true.
    for (const auto& preset : presets()) {
        SimulationParams candidate;
        candidate.seed = params_.seed;
        candidate.rewards = params_.rewards;
        const auto applied = qnav::applyPreset(candidate, preset.name);
        if (applied.ok() && *applied == params_) {
            presetBox_->setCurrentIndex(presetBox_->findData(QString::fromStdString(preset.name)));
            return;
        }
    }
    presetBox_->setCurrentIndex(-1);
}

void ParametersPanel::applyPreset(const QString& name) {
    SimulationParams next;
    next.seed = params_.seed;
    next.rewards = params_.rewards;
    const auto applied = qnav::applyPreset(next, name.toStdString());
    if (!applied.ok()) {
        errorLabel_->setText(QString::fromStdString(applied.errorText()));
        errorLabel_->show();
        return;
    }
    errorLabel_->hide();
    params_ = *applied;
    refreshEditors();
    emit paramsEdited(params_);
}

}  // namespace qnav
