# Qt Test tests of the widgets, run on the offscreen platform.
