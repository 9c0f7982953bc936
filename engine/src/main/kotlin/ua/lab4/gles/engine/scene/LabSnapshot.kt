package ua.lab4.gles.engine.scene

import ua.lab4.gles.engine.lighting.LightingControls

/**
 * The saved state of a [LightingLab]: the mode, each scene's [Scene.saveState], its workbench controls
 * ([LightingControls.toFloats]) and probe ([VectorProbe.saveState]), and the probe switch. Modes missing from a map
 * keep what they have. A plain holder: its arrays are compared by identity, so compare snapshots field by field.
 */
public data class LabSnapshot(
    val mode: Mode,
    val sceneStates: Map<Mode, FloatArray>,
    val controls: Map<Mode, FloatArray> = emptyMap(),
    val probes: Map<Mode, FloatArray> = emptyMap(),
    val probing: Boolean = false
)
