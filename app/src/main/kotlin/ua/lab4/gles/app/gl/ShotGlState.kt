package ua.lab4.gles.app.gl

import org.joml.Vector3f
import ua.lab4.gles.engine.camera.CoveredEdges
import ua.lab4.gles.engine.input.ScreenRay
import ua.lab4.gles.engine.scene.LabSnapshot
import ua.lab4.gles.engine.scene.LightingLab

/**
 * What the GL thread knows of the frame a report shot shows: the lab's [snapshot], what the UI [covered], the
 * probed point's pixel in the GL view ([probePixel], null when no probe is shown) and the animation [time]
 * (seconds) the frame is drawn at. Taken once per shot ([LabSurfaceView.readForShot]), never per frame.
 */
class ShotGlState(
    val snapshot: LabSnapshot,
    val covered: CoveredEdges,
    val probePixel: Pair<Int, Int>?,
    val time: Double
) {
    companion object {
        /** GL thread: what [lab] shows now, its [snapshot] taken, at animation time [time]. */
        fun read(lab: LightingLab, snapshot: LabSnapshot, time: Double): ShotGlState {
            val probe = lab.scene.probe
            val xy = FloatArray(2)
            // Its arrows are drawn (the switch on or off) where it is in front of the eye.
            val point = if (probe.active) Vector3f(probe.worldPoint(lab.scene)) else null
            val shown = point != null && ScreenRay().project(lab.viewProjection, point, lab.width, lab.height, xy)
            return ShotGlState(snapshot, lab.covered, if (shown) xy[0].toInt() to xy[1].toInt() else null, time)
        }
    }
}
