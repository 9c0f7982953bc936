package ua.lab4.gles.app

import android.os.Bundle
import ua.lab4.gles.engine.scene.LabSnapshot
import ua.lab4.gles.engine.scene.Mode

/**
 * Saves a [LabSnapshot] (scenes, workbench controls, probes, the probe switch) and the animation time (Double seconds) into a Bundle and reads them back (rotation, process
 * death). Garbage read back is bounded by the engine (AnimationClock.restore, Scene.restoreState).
 */
object LabStateBundle {
    private const val MODE = "lab4.mode"
    private const val TIME = "lab4.animationSeconds"
    private const val SCENE = "lab4.scene."
    private const val CONTROLS = "lab4.controls."
    private const val PROBE = "lab4.probe."
    private const val PROBING = "lab4.probing"

    fun write(bundle: Bundle, snapshot: LabSnapshot, animationSeconds: Double) {
        bundle.putString(MODE, snapshot.mode.name)
        bundle.putDouble(TIME, animationSeconds)
        for ((mode, state) in snapshot.sceneStates) bundle.putFloatArray(SCENE + mode.name, state)
        for ((mode, state) in snapshot.controls) bundle.putFloatArray(CONTROLS + mode.name, state)
        for ((mode, state) in snapshot.probes) bundle.putFloatArray(PROBE + mode.name, state)
        bundle.putBoolean(PROBING, snapshot.probing)
    }

    /** The saved snapshot, or null when [bundle] holds none (or an unknown mode). */
    fun read(bundle: Bundle?): Pair<LabSnapshot, Double>? {
        val name = bundle?.getString(MODE) ?: return null
        val mode = Mode.entries.firstOrNull { it.name == name } ?: return null
        fun arrays(prefix: String) =
            Mode.entries.mapNotNull { m -> bundle.getFloatArray(prefix + m.name)?.let { m to it } }.toMap()
        val snapshot = LabSnapshot(
            mode,
            arrays(SCENE),
            arrays(CONTROLS),
            arrays(PROBE),
            bundle.getBoolean(PROBING, false)
        )
        return snapshot to bundle.getDouble(TIME, 0.0)
    }
}
