package ua.lab4.gles.engine.camera

import kotlin.math.cos
import kotlin.math.sin
import org.joml.Matrix4f
import org.joml.Vector3f
import org.joml.Vector3fc

/**
 * A camera that does not move with input but frames [points] (the scene's bounds, the light's start included) for
 * every view size ([Framing]): it looks down at them from the +z side, [portraitElevation] degrees above the horizon
 * in portrait, [landscapeElevation] in landscape (a steeper look in portrait makes a flat quad taller on a tall
 * screen). Right-handed, y up, degrees. GL thread only.
 */
internal class FramedCamera(
    private val points: List<Vector3fc>,
    private val portraitElevation: Float,
    private val landscapeElevation: Float
) : Camera {
    private val eyePosition = Vector3f()
    private val target = Vector3f()

    override val eye: Vector3fc get() = eyePosition

    init {
        frame(1, 1, CoveredEdges.NONE)
    }

    override fun viewMatrix(dest: Matrix4f): Matrix4f = dest.setLookAt(eyePosition, target, Y_UP)

    override fun frame(width: Int, height: Int, covered: CoveredEdges) {
        val elevation = Math.toRadians((if (width < height) portraitElevation else landscapeElevation).toDouble())
        val direction = Vector3f(0f, sin(elevation).toFloat(), cos(elevation).toFloat())
        Framing.fit(points, direction, width, height, eyePosition, target, covered)
    }

    public companion object {
        /** The four corners of a [size] × [size] square in the plane y = 0 centred on the origin (a quad, a board). */
        public fun groundSquare(size: Float): List<Vector3fc> = listOf(-1f to -1f, 1f to -1f, -1f to 1f, 1f to 1f).map {
            Vector3f(it.first * size / 2f, 0f, it.second * size / 2f)
        }
    }
}
