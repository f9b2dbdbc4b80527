<?xml version="1.0" encoding="UTF-8"?>
<!-- MIME types of ContourLab files (shared-mime-info), installed to
     share/mime/packages/contourlab.xml; the desktop file opens the scenario type and
     G-code with the GUI. docs/user-guide.md, section "Files and double-click", says the
     naming convention:
     - a scenario is NAME.contourlab.json; a plain NAME.json that holds
       "sampling_time_s" and "path" in its first 8 KiB is recognised by content where
       the desktop sniffs JSON files (the shipped presets are of this kind);
     - a capture (a machine's recording, SPEC section 10) is NAME.capture.json, or by
       content: "capture" and "format" in the first 8 KiB;
     - G-code: shared-mime-info's text/x.gcode knows *.gcode; LinuxCNC's *.ngc is added
       here with a higher weight than the Neo-Geo Pocket ROM glob that also claims it. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-contourlab-scenario">
    <comment>ContourLab scenario</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="text-x-generic"/>
    <icon name="contourlab"/>
    <glob pattern="*.contourlab.json" weight="80"/>
    <magic priority="80">
      <match type="string" value="&quot;sampling_time_s&quot;" offset="0:8192">
        <match type="string" value="&quot;path&quot;" offset="0:8192"/>
      </match>
    </magic>
  </mime-type>
  <mime-type type="application/x-contourlab-capture">
    <comment>ContourLab machine capture</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="text-x-generic"/>
    <icon name="contourlab"/>
    <glob pattern="*.capture.json" weight="80"/>
    <magic priority="80">
      <match type="string" value="&quot;capture&quot;" offset="0:8192">
        <match type="string" value="&quot;format&quot;" offset="0:8192"/>
      </match>
    </magic>
  </mime-type>
  <mime-type type="text/x.gcode">
    <glob pattern="*.ngc" weight="60"/>
  </mime-type>
</mime-info>
