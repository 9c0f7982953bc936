package ua.lab4.gles.engine.scene

import ua.lab4.gles.engine.lighting.LightingControls

/**
 * The saved state of a [LightingLab]: the mode, each scene's [Scene.saveState], its workbench controls and probe
 * ([VectorProbe.saveState]), and the probe switch. Modes missing from a map keep what they have; controls that were
 * saved but did not read back ([LabSnapshotCodec.read]) are null: the mode's defaults. A plain holder: its arrays
 * are compared by identity, so compare snapshots field by field.
 */
public data class LabSnapshot(
    val mode: Mode,
    val sceneStates: Map<Mode, FloatArray>,
    val controls: Map<Mode, LightingControls?> = emptyMap(),
    val probes: Map<Mode, FloatArray> = emptyMap(),
    val probing: Boolean = false
) {
    internal companion object {
        /** The saved state of [scenes] with [mode] shown and the probe switch [probing]. */
        fun of(mode: Mode, scenes: Map<Mode, Scene>, probing: Boolean): LabSnapshot = LabSnapshot(
            mode,
            Mode.entries.associateWith { scenes.getValue(it).saveState() },
            Mode.entries.associateWith { scenes.getValue(it).controls },
            Mode.entries.associateWith { scenes.getValue(it).probe.saveState() },
            probing
        )
    }

    /**
     * Puts each scene's state, controls and probe back into [scenes]: a state of the wrong form is ignored by the
     * scene, null controls give the mode's defaults, a probe not on a front face is cleared
     * ([VectorProbe.restoreState]).
     */
    internal fun applyTo(scenes: Map<Mode, Scene>) {
        for ((m, state) in sceneStates) scenes[m]?.restoreState(state)
        for ((m, state) in controls) {
            val s = scenes[m] ?: continue
            s.controls = state ?: s.defaultControls
        }
        for ((m, state) in probes) scenes[m]?.let { it.probe.restoreState(state, it.objects) }
    }
}
