<?xml version="1.0" encoding="UTF-8"?>
<!-- The scan formats Opal opens. shared-mime-info already knows STL and OBJ; PLY, which
     desktop scanners write, it does not. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="model/x-ply">
    <comment>PLY polygon mesh</comment>
    <generic-icon name="model-x-generic"/>
    <magic priority="50">
      <match type="string" offset="0" value="ply&#10;"/>
      <match type="string" offset="0" value="ply&#13;&#10;"/>
    </magic>
    <glob pattern="*.ply"/>
  </mime-type>
  <mime-type type="model/stl">
    <comment>STL model</comment>
    <glob pattern="*.stl"/>
  </mime-type>
  <mime-type type="model/obj">
    <comment>OBJ model</comment>
    <glob pattern="*.obj"/>
  </mime-type>
</mime-info>
