# Qt Widgets and Qt Charts on top of the core, one target per folder, dependencies pointing one way:
#   text <- scene, charts (numbers as the window shows them)
#   scene, charts <- figures (the CLI links figures and the core, nothing above)
#   charts <- panels; scene, panels <- session <- editor <- shell (with figures) <- app/gui
#   scene    the maze drawn: walls, obstacles, the robot with its sonar cones, the trail
#   charts   the paper's figures as live charts and the series behind them
#   figures  figures written to files (PNG, SVG): what `qnav-cli reproduce` and `compare` draw
#   panels   the parameter panel, the Q-table and reward tables, the chart tabs, "This step"
#   session  the run behind the window: the controller, the views kept in step, its files
#   editor   the maze editor (edit mode)
#   shell    the window that assembles them, its menus and the qnav program
add_subdirectory(text)
add_subdirectory(scene)
add_subdirectory(charts)
add_subdirectory(figures)
add_subdirectory(panels)
add_subdirectory(session)
add_subdirectory(editor)
add_subdirectory(shell)
