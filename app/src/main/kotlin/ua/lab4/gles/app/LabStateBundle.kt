package ua.lab4.gles.app

import android.os.Bundle
import ua.lab4.gles.engine.scene.AnimationClock
import ua.lab4.gles.engine.scene.LabSnapshot
import ua.lab4.gles.engine.scene.LabSnapshotCodec
import ua.lab4.gles.engine.scene.LightingLab

/**
 * Saves a [LabSnapshot] (scenes, workbench controls, probes, the probe switch), the animation time (Double seconds) and
 * whether the workbench panel is open into a Bundle and reads them back (rotation, process death): the one home of the
 * activity's saved state. The snapshot's entries are the engine's [LabSnapshotCodec] ones, each key prefixed with
 * `lab4.` (the controls by name, `lab4.controls.PYRAMID.ka`; a Bundle saved before 2026-12-25 holds them as one
 * float array a mode, which the codec still reads); the app's own two keys are `lab4.ui.*`, which no codec key is.
 * Garbage read back is bounded by the engine (AnimationClock.restore, Scene.restoreState, the codec's null controls).
 */
object LabStateBundle {
    private const val PREFIX = "lab4."
    private const val TIME = "lab4.ui.animationSeconds"
    private const val PANEL_OPEN = "lab4.ui.panelOpen"

    /** Whether the workbench panel was open; false when nothing was saved. */
    fun panelOpen(bundle: Bundle?): Boolean = bundle?.getBoolean(PANEL_OPEN, false) ?: false

    fun writePanelOpen(bundle: Bundle, open: Boolean) = bundle.putBoolean(PANEL_OPEN, open)

    fun write(bundle: Bundle, snapshot: LabSnapshot, animationSeconds: Double) {
        LabSnapshotCodec.write(
            snapshot,
            object : LabSnapshotCodec.Sink {
                override fun putString(key: String, value: String) = bundle.putString(PREFIX + key, value)

                override fun putFloat(key: String, value: Float) = bundle.putFloat(PREFIX + key, value)

                override fun putFloats(key: String, value: FloatArray) = bundle.putFloatArray(PREFIX + key, value)

                override fun putBoolean(key: String, value: Boolean) = bundle.putBoolean(PREFIX + key, value)
            }
        )
        bundle.putDouble(TIME, animationSeconds)
    }

    /** A new lab in the state saved in [bundle], with [clock] at its saved time; a fresh lab when nothing was saved. */
    fun restoreLab(bundle: Bundle?, clock: AnimationClock): LightingLab = LightingLab().apply {
        read(bundle)?.let { (snapshot, seconds) ->
            restore(snapshot)
            clock.restore(seconds)
        }
    }

    /** The saved snapshot, or null when [bundle] holds none (or an unknown mode). */
    fun read(bundle: Bundle?): Pair<LabSnapshot, Double>? {
        if (bundle == null) return null
        val snapshot = LabSnapshotCodec.read(
            object : LabSnapshotCodec.Source {
                override fun string(key: String): String? = bundle.getString(PREFIX + key)

                // Another kind under the key reads as NaN, which no control takes: the mode's defaults.
                override fun float(key: String): Float? =
                    if (bundle.containsKey(PREFIX + key)) bundle.getFloat(PREFIX + key, Float.NaN) else null

                override fun floats(key: String): FloatArray? = bundle.getFloatArray(PREFIX + key)

                override fun boolean(key: String): Boolean? =
                    if (bundle.containsKey(PREFIX + key)) bundle.getBoolean(PREFIX + key) else null
            }
        ) ?: return null
        return snapshot to bundle.getDouble(TIME, 0.0)
    }
}
