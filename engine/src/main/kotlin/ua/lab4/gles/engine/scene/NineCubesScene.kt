package ua.lab4.gles.engine.scene

import org.joml.Matrix4fc
import org.joml.Vector3f
import org.joml.Vector3fc
import ua.lab4.gles.engine.geometry.MeshBuilder
import ua.lab4.gles.engine.input.FlightController
import ua.lab4.gles.engine.lighting.Lighting

/**
 * Nine Cubes: 27 cubes in a 3 × 3 × 3 grid, no chessboard; the light sits at the eye and is not drawn; touch flies
 * the camera ([FlightController]). Ambient fades with distance too (Lighting.NINE_CUBES), so near cubes are bright
 * and far ones go dark. The start view looks at the grid's centre from a direction chosen (by ray casting) so that
 * no cube hides another: all 27 are visible.
 */
class NineCubesScene : Scene(Mode.NINE_CUBES, Lighting.NINE_CUBES) {
    private val flightCamera = FlightCamera(START_EYE).apply { lookAt(START_EYE, Vector3f(0f)) }

    /** Flies [camera] with touch. */
    val flight = FlightController(flightCamera)

    override val objects = CUBE_COLORS.indices.map { SceneObject(CUBES[it], CUBE_COLORS[it]) }
    override val camera: FlightCamera get() = flightCamera
    override val light: Vector3fc get() = flightCamera.eye
    override val drawsLight: Boolean get() = false

    override fun touch(x: Float, y: Float, pointerCount: Int, width: Int, height: Int, viewProjection: Matrix4fc) =
        flight.touch(x, y, pointerCount, width, height)

    override fun saveState(): FloatArray {
        val e = flightCamera.eye
        return floatArrayOf(e.x(), e.y(), e.z(), flightCamera.yaw, flightCamera.pitch)
    }

    override fun restoreState(state: FloatArray) {
        if (state.size == 5) flightCamera.set(state[0], state[1], state[2], state[3], state[4])
    }

    companion object {
        /** Distance between neighbouring cube centres. */
        const val SPACING = 2.4f
        const val HALF_SIZE = 0.4f
        val START_EYE: Vector3fc = Vector3f(1.7f, 3.7f, 8.25f)

        /** Cube centres, x fastest, then y, then z, from (-SPACING, -SPACING, -SPACING). */
        val CENTERS: List<Vector3fc> = (0 until 27).map { i ->
            Vector3f((i % 3 - 1) * SPACING, (i / 3 % 3 - 1) * SPACING, (i / 9 - 1) * SPACING)
        }
        private val CUBES = CENTERS.map { MeshBuilder().cube(it, HALF_SIZE).build() }

        /** A soft colour per cube, so the grid reads as 27 separate objects. */
        private val CUBE_COLORS: List<Vector3fc> = CENTERS.indices.map { i ->
            Vector3f(0.55f + 0.2f * (i % 3), 0.55f + 0.2f * (i / 3 % 3), 0.95f - 0.2f * (i / 9))
        }
    }
}
