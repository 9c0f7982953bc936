package ua.lab4.gles.engine.scene

import org.joml.Vector3f
import ua.lab4.gles.engine.geometry.MeshBuilder
import ua.lab4.gles.engine.input.LightBox
import ua.lab4.gles.engine.lighting.Lighting

/**
 * Pyramid: a pyramid turning about the vertical (y) axis at [SPEED_RADIANS_PER_SECOND] above an 8 × 8 chessboard,
 * full Phong with attenuation. The light starts in front of, above and a little right of the pyramid, between it
 * and the viewer (found by sweeping light positions through the formula): each side face passes through the
 * mirror direction as it turns, a bright highlight runs along its lower edge about 0.2 s after it faces the viewer.
 */
class PyramidScene : LitByDraggedLight(Mode.PYRAMID, Lighting.PYRAMID, Vector3f(0.5f, 1.8f, 1.1f), BOX) {
    /** The turning pyramid (drawn last, after the board). */
    val pyramid = SceneObject(PYRAMID, Vector3f(0.9f, 0.3f, 0.2f))

    override val objects = listOf(
        SceneObject(BOARD_LIGHT, Vector3f(0.85f, 0.85f, 0.8f)),
        SceneObject(BOARD_DARK, Vector3f(0.2f, 0.22f, 0.25f)),
        pyramid
    )
    override val camera: Camera = FixedCamera(Vector3f(0f, 3.3f, 4.4f), Vector3f(0f, 0.5f, 0f))
    override val animates: Boolean get() = true

    /** The pyramid's current turn about y, radians. */
    var angle = 0f
        private set

    override fun update(timeSeconds: Float) {
        if (!timeSeconds.isFinite()) return
        angle = ((timeSeconds.toDouble() * SPEED_RADIANS_PER_SECOND) % (2.0 * Math.PI)).toFloat()
        pyramid.model.rotationY(angle)
    }

    companion object {
        /** Constant angular speed: 45° a second. */
        const val SPEED_RADIANS_PER_SECOND = (Math.PI / 4).toFloat()
        const val BOARD_SIZE = 4f
        const val BOARD_SQUARES = 8
        const val BASE_Y = 0.25f
        const val HALF_BASE = 0.75f
        const val HEIGHT = 1.3f

        val BOX = LightBox(-2.5f, 2.5f, 0.4f, 3.5f, -2.5f, 3f)

        private val PYRAMID = MeshBuilder().pyramid(Vector3f(0f, BASE_Y, 0f), HALF_BASE, HEIGHT).build()
        private val BOARD_LIGHT = MeshBuilder().chessboard(BOARD_SQUARES, BOARD_SIZE, 0f, 0).build()
        private val BOARD_DARK = MeshBuilder().chessboard(BOARD_SQUARES, BOARD_SIZE, 0f, 1).build()
    }
}
