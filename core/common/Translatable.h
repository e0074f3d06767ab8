#pragma once
// Marks an English text of the core that the GUI shows translated (a parameter's name, a preset's
// description, a scenario's text, a maze problem). The core stays free of Qt: here the macro is
// the text itself, and the CLI prints it as it is. lupdate collects the marked texts with their
// context (resources/translations: QNAV_TRANSLATABLE is declared an alias of QT_TRANSLATE_NOOP),
// and the GUI looks them up with QCoreApplication::translate(context, text)
// (widgets/panels/CoreText.h).
#define QNAV_TRANSLATABLE(context, text) text
