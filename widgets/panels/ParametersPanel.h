#pragma once
// Every core parameter as an editor, generated from the ParamRegistry: the name a student reads
// with its unit, a tooltip with the key, its meaning in the paper, its range and when it acts, a
// mark on those that act only from the next episode or after "Reset learning" (a banner names
// the edited ones still waiting), and the presets. Invalid text never reaches the simulation:
// the field turns red and says why.

#include "core/config/ParamRegistry.h"
#include "core/params/SimulationParams.h"

#include <QWidget>

#include <map>
#include <string>
#include <vector>

class QComboBox;
class QLabel;

namespace qnav {

class ParametersPanel : public QWidget {
    Q_OBJECT
  public:
    explicit ParametersPanel(QWidget* parent = nullptr);

    void setParams(const SimulationParams& params);
    const SimulationParams& params() const { return params_; }
    /// The banner naming the edited keys that wait for the next episode and for Reset learning
    /// (hidden when none waits).
    void setPendingKeys(const std::vector<const ParamSpec*>& nextEpisode,
                        const std::vector<const ParamSpec*>& afterReset);
    /// The banner's text, empty when hidden (for tests).
    QString pendingText() const;
    /// The mark after a key's name: "" (acts now), kNextEpisodeMark or kResetMark.
    static QString timingMark(ParamTiming timing);
    static constexpr const char* kNextEpisodeMark = "\u21E5";  // ⇥
    static constexpr const char* kResetMark = "\u27F2";        // ⟲
    /// The editor of `key` (for tests).
    QWidget* editorFor(const std::string& key) const;

  signals:
    void paramsEdited(const qnav::SimulationParams& params);
    void resetLearningRequested();

  protected:
    /// Enter or Esc in a field ends the editing (Esc puts the value back) and gives the keyboard
    /// back to the window, so that Space and N run again.
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    void applyText(const std::string& key, const QString& text);
    void refreshEditors();
    void applyPreset(const QString& name);
    /// Selects the preset that the parameters match, or shows "custom".
    void showMatchingPreset();

    SimulationParams params_;
    std::map<std::string, QWidget*> editors_;
    QComboBox* presetBox_ = nullptr;
    QWidget* pendingBanner_ = nullptr;
    QLabel* pendingLabel_ = nullptr;
    QWidget* resetButton_ = nullptr;
    QLabel* errorLabel_ = nullptr;
    bool refreshing_ = false;
};

}  // namespace qnav
