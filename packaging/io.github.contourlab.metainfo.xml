<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata (installed to share/metainfo); checked by the ctest
     release.appstream with appstreamcli validate (no network). The screenshot is
     docs/images/main_window.png (made by docs/images/make.sh), referenced by its URL
     in the repository because AppStream wants an http(s) address. -->
<component type="desktop-application">
  <id>io.github.contourlab</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>GPL-3.0-or-later</project_license>
  <name>ContourLab</name>
  <summary>Simulate and tune the contour error of CNC machines</summary>
  <developer_name>ContourLab developers</developer_name>
  <description>
    <p>
      ContourLab simulates how far a CNC machine's tool leaves the programmed path. Load or draw a
      toolpath (lines, arcs, splines, NURBS, G-code, DXF), pick the axis dynamics, a contour-error
      model and a controller, tune the gains live and watch the contour error in magnified XY plots,
      ballbar-style polar plots and error-versus-time plots.
    </p>
    <p>Features:</p>
    <ul>
      <li>Every change re-simulates at once, so a gain can be tuned by eye</li>
      <li>The set-ups of published contouring-control papers as presets, with the papers' numbers beside ours</li>
      <li>Recorded machine captures analysed, axis plants identified, LinuxCNC gains exported</li>
      <li>Ballbar tests with ISO 230-4 style figures and a diagnosis of the machine errors</li>
      <li>Plots as PNG, PDF and SVG, traces as CSV, metrics as JSON, CSV or Markdown, PDF reports</li>
    </ul>
    <p>
      The same engine runs headless as contourlab-cli, for scripts and batch studies.
    </p>
  </description>
  <launchable type="desktop-id">contourlab.desktop</launchable>
  <url type="homepage">https://github.com/contourlab/contourlab</url>
  <url type="bugtracker">https://github.com/contourlab/contourlab/issues</url>
  <url type="help">https://github.com/contourlab/contourlab/blob/main/docs/user-guide.md</url>
  <screenshots>
    <screenshot type="default">
      <caption>A circle at 62 mm/s: the contour error magnified around the path, the gains beside it</caption>
      <image>https://raw.githubusercontent.com/contourlab/contourlab/main/docs/images/main_window.png</image>
    </screenshot>
  </screenshots>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <keywords>
    <keyword>CNC</keyword>
    <keyword>contouring</keyword>
    <keyword>servo</keyword>
    <keyword>G-code</keyword>
    <keyword>ballbar</keyword>
  </keywords>
  <provides>
    <binary>contourlab</binary>
    <binary>contourlab-cli</binary>
    <mediatype>application/x-contourlab-scenario</mediatype>
    <mediatype>application/x-contourlab-capture</mediatype>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-18">
      <description>
        <p>The first release.</p>
        <ul>
          <li>Toolpaths from lines to NURBS, G-code, DXF and CSV; axis plants with friction and backlash</li>
          <li>Six contour-error estimators and the CCC, VGCCC, CEC and neural contour controllers</li>
          <li>The desktop application with live tuning, and contourlab-cli for scripts</li>
          <li>Captures, plant identification, ballbar tests and LinuxCNC export</li>
          <li>A user guide inside the application, man pages and bash completion</li>
        </ul>
      </description>
    </release>
  </releases>
</component>
