<?xml version="1.0" encoding="UTF-8"?>
<!-- Mountwise's file types (shared-mime-info). Both are JSON; the double extension tells them
     apart from other JSON files (a longer glob wins over *.json). -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-mountwise-device">
    <comment>Mountwise device</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="mountwise"/>
    <glob pattern="*.device.json"/>
  </mime-type>
  <mime-type type="application/x-mountwise-design">
    <comment>Mountwise design</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="mountwise"/>
    <glob pattern="*.design.json"/>
  </mime-type>
</mime-info>
