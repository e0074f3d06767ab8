<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>MazeEdits</name>
    <message numerus="yes">
        <source>%n items</source>
        <translation>
            <numerusform>%n item</numerusform>
            <numerusform>%n items</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n walls</source>
        <translation>
            <numerusform>%n wall</numerusform>
            <numerusform>%n walls</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n boxes</source>
        <translation>
            <numerusform>%n box</numerusform>
            <numerusform>%n boxes</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n cones</source>
        <translation>
            <numerusform>%n cone</numerusform>
            <numerusform>%n cones</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>qnav::Autosave</name>
    <message numerus="yes">
        <source>Restored the session saved at %1: %n step(s)%2</source>
        <translation>
            <numerusform>Restored the session saved at %1: %n step%2</numerusform>
            <numerusform>Restored the session saved at %1: %n steps%2</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n older session(s) stay in %1 as they are.</source>
        <translation>
            <numerusform>%n older session stays in %1 as it is.</numerusform>
            <numerusform>%n older sessions stay in %1 as they are.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>qnav::MazeEditor</name>
    <message numerus="yes">
        <source>the maze has %n error(s): %1</source>
        <translation>
            <numerusform>the maze has %n error: %1</numerusform>
            <numerusform>the maze has %n errors: %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Imported %1 (%n warning(s); Save maze as… writes it as a QNav maze)</source>
        <translation>
            <numerusform>Imported %1 (%n warning; Save maze as… writes it as a QNav maze)</numerusform>
            <numerusform>Imported %1 (%n warnings; Save maze as… writes it as a QNav maze)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>qnav::ParameterSweepDialog</name>
    <message numerus="yes">
        <source>Every cell runs every seed with the window&apos;s other parameters (%n episode(s) of at most %1 steps); the heat maps use episode 1.</source>
        <translation>
            <numerusform>Every cell runs every seed with the window&apos;s other parameters (%n episode of at most %1 steps); the heat maps use episode 1.</numerusform>
            <numerusform>Every cell runs every seed with the window&apos;s other parameters (%n episodes of at most %1 steps); the heat maps use episode 1.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>qnav::SessionFiles</name>
    <message numerus="yes">
        <source>Re-creating the %Ln step(s) of %1...</source>
        <translation>
            <numerusform>Re-creating the %Ln step of %1...</numerusform>
            <numerusform>Re-creating the %Ln steps of %1...</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The run of %n step(s) has changes that are not saved. Save the experiment first, or discard the run?</source>
        <translation>
            <numerusform>The run of %n step has changes that are not saved. Save the experiment first, or discard the run?</numerusform>
            <numerusform>The run of %n steps has changes that are not saved. Save the experiment first, or discard the run?</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>qnav::SimulationController</name>
    <message numerus="yes">
        <source>All %n episode(s) done; paused. Space runs episode %1.</source>
        <translation>
            <numerusform>%n episode done; paused. Space runs episode %1.</numerusform>
            <numerusform>All %n episodes done; paused. Space runs episode %1.</numerusform>
        </translation>
    </message>
</context>
</TS>
