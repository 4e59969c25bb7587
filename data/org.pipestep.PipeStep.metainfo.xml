<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: MIT -->
<component type="desktop-application">
  <id>org.pipestep.PipeStep</id>
  <metadata_license>MIT</metadata_license>
  <project_license>MIT</project_license>
  <name>PipeStep</name>
  <summary>Step through the z-buffer rendering pipeline and check every number</summary>
  <description>
    <p>
      PipeStep is a step-through debugger for the z-buffer rendering pipeline that a university
      lecture on 3D graphics teaches: transforms with homogeneous coordinates, turning the
      scene so that the viewer looks along z, fitting it to the window, removing the polygons
      that face away, flat Lambert shading, edge lists, the z-buffer and the image, then
      Gouraud and Phong shading.
    </p>
    <p>
      It runs the pipeline one stage, polygon or scanline at a time and shows every number a
      student can check by hand: the combined matrix, each polygon's normal and cosine, the
      shading sums, the edge lists, the depth test at any pixel and the z-buffer as a depth
      heatmap. It comes with lessons that ask the student to predict the next number, writes
      handouts and worksheets, compares two runs or a student's own renderer's image with the
      lecture's, and exports snapshots and animations for slides.
    </p>
  </description>
  <launchable type="desktop-id">pipestep.desktop</launchable>
  <url type="homepage">https://pipestep.org</url>
  <categories>
    <category>Education</category>
    <category>Science</category>
    <category>Graphics</category>
  </categories>
  <keywords>
    <keyword>z-buffer</keyword>
    <keyword>rendering pipeline</keyword>
    <keyword>3D graphics</keyword>
  </keywords>
  <provides>
    <binary>pipestep</binary>
    <binary>pipestep-cli</binary>
    <mediatype>model/obj</mediatype>
  </provides>
  <screenshots>
    <screenshot type="default">
      <caption>A polygon's scanline drawn into the z-buffer, with the shading worked out</caption>
      <image>https://pipestep.org/screenshots/04-scanline.png</image>
    </screenshot>
  </screenshots>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-18">
      <description>
        <p>The pipeline of the lecture step by step, lessons with handouts, comparisons,
        a student's own renderer checked, animations for slides.</p>
      </description>
    </release>
  </releases>
</component>
