<?xml version="1.0" encoding="utf-8"?>
<resources>
    <string name="app_name">Lab4_GLES</string>
    <string name="mode_diffuse">Diffuse lighting</string>
    <string name="mode_specular">Specular lighting</string>
    <string name="mode_pyramid">Pyramid</string>
    <string name="mode_nine_cubes">Nine Cubes</string>
    <string name="hint_diffuse">Ambient + diffuse, dimmed by 1/(1 + d²).\nDrag: move the light. Two fingers up/down: raise or lower it.</string>
    <string name="hint_specular">Ambient + specular (p = 200), no dimming.\nDrag: move the light. Two fingers up/down: raise or lower it.</string>
    <string name="hint_pyramid">Ambient + diffuse + specular, dimmed by distance.\nDrag: move the light. Two fingers up/down: raise or lower it.</string>
    <string name="hint_nine_cubes">Light at the camera: near cubes bright, far ones dark.\nDrag left/right: turn. Drag up/down: fly forward/back. Two fingers up/down: pitch.</string>
    <string name="no_gles3">This device does not support OpenGL ES 3, which Lab4_GLES needs to draw its scenes.</string>
    <string name="render_failed">The shaders could not be built on this device:\n%1$s</string>
</resources>
