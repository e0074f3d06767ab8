#include "widgets/charts/ActionValueToggleGrid.h"

#include "widgets/text/ValueRowText.h"

#include "core/learning/ValueRows.h"
#include "widgets/charts/AllActionValuesChart.h"

#include <QCheckBox>
#include <QGridLayout>
#include <QLabel>
#include <QLineSeries>
#include <QPainter>
#include <QPixmap>
#include <QToolButton>

namespace qnav {

namespace {
QIcon lineIcon(const QColor& color) {
    QPixmap pixmap(28, 10);
    pixmap.fill(Qt::transparent);
    QPainter painter(&pixmap);
    QPen pen(color, 3.0);
    painter.setPen(pen);
    painter.drawLine(1, 5, 27, 5);
    return QIcon(pixmap);
}
}  // namespace

ActionValueToggleGrid::ActionValueToggleGrid(AllActionValuesChart* chart, QWidget* parent)
    : QWidget(parent), chart_(chart), grid_(new QGridLayout(this)) {
    grid_->setContentsMargins(2, 2, 2, 2);
    grid_->setHorizontalSpacing(4);
    grid_->setVerticalSpacing(0);
}

void ActionValueToggleGrid::rebuild(const ValueRows& rows) {
    while (QLayoutItem* item = grid_->takeAt(0)) {
        delete item->widget();
        delete item;
    }
    const int states = chart_->stateCount();
    if (states <= 0 || states > 12) {
        auto* note = new QLabel(
            rows.areStates()
                ? tr("%1 states: too many to pick here; the chart shows them all").arg(states)
            : rows.areFeatures()
                ? tr("Linear Q has no states: the chart shows the weights of its %1 features, "
                     "w(f, L), w(f, R), w(f, F) for each")
                      .arg(states)
                : tr("DQN has no table of values to draw here: its Q-values are the network's "
                     "outputs at each observation (This step writes them)."));
        // Wrapped: one long line would widen the charts dock, and with it the window, past a
        // 1024x768 screen in presentation mode's large font.
        note->setWordWrap(true);
        grid_->addWidget(note, 0, 0);
        return;
    }
    std::vector<std::vector<QCheckBox*>> boxes(static_cast<std::size_t>(states));
    for (int a = 0; a < 3; ++a) {
        auto* header = new QToolButton;
        header->setText(QString("LRF")[a]);
        header->setToolTip(tr("Show only the %1 lines").arg(QString("LRF")[a]));
        header->setAutoRaise(true);
        grid_->addWidget(header, 0, a + 1, Qt::AlignCenter);
        connect(header, &QToolButton::clicked, this, [boxes, a]() mutable {
            for (auto& row : boxes)
                for (int k = 0; k < 3; ++k)
                    row[static_cast<std::size_t>(k)]->setChecked(k == a);
        });
    }
    for (int s = 0; s < states; ++s) {
        auto* header = new QToolButton;
        header->setText(valueRowLabel(rows, s));
        header->setToolTip(tr("Show only this state's lines (click again on another to switch)"));
        header->setAutoRaise(true);
        grid_->addWidget(header, s + 1, 0);
        for (int a = 0; a < 3; ++a) {
            auto* box = new QCheckBox;
            box->setIcon(lineIcon(AllActionValuesChart::lineColor(s, a, states)));
            box->setToolTip(tr("Q(%1, %2)").arg(valueRowLabel(rows, s), QString("LRF")[a]));
            QLineSeries* series = chart_->series(s, a);
            box->setChecked(series && series->isVisible());
            connect(box, &QCheckBox::toggled, this, [series](bool on) {
                if (series)
                    series->setVisible(on);
            });
            grid_->addWidget(box, s + 1, a + 1);
            boxes[static_cast<std::size_t>(s)].push_back(box);
        }
    }
    for (int s = 0; s < states; ++s) {
        auto* header = qobject_cast<QToolButton*>(grid_->itemAtPosition(s + 1, 0)->widget());
        connect(header, &QToolButton::clicked, this, [boxes, s]() mutable {
            for (std::size_t r = 0; r < boxes.size(); ++r)
                for (auto* box : boxes[r])
                    box->setChecked(static_cast<int>(r) == s);
        });
    }
    auto* all = new QToolButton;
    all->setText(tr("all"));
    all->setAutoRaise(true);
    grid_->addWidget(all, states + 1, 0);
    connect(all, &QToolButton::clicked, this, [boxes]() mutable {
        for (auto& row : boxes)
            for (auto* box : row)
                box->setChecked(true);
    });
    grid_->setRowStretch(states + 2, 1);
}

}  // namespace qnav
