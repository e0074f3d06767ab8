# The maze editor: a maze document with undoable commands, the drawing tools on the maze
# view, the property and validation panels, templates and imports, and the edit mode that hands
# the maze to the session. It joins a window through MazeEditor::Hooks, never the window class.
add_library(qnav_editor STATIC
  MazeItemRef.h MazeItemRef.cpp
  MazeDocument.h MazeDocument.cpp
  MazeCommands.h MazeCommands.cpp
  EditorOverlayItem.h EditorOverlayItem.cpp
  EditorTools.h EditorTools.cpp
  PropertyPanel.h PropertyPanel.cpp
  ValidationPanel.h ValidationPanel.cpp
  TemplateDialog.h TemplateDialog.cpp
  ImportDialog.h ImportDialog.cpp
  MazeEditor.h MazeEditor.cpp
)
target_link_libraries(qnav_editor PUBLIC qnav_session PRIVATE qnav_warnings)
