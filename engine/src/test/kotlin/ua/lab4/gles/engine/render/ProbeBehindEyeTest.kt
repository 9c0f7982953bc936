package ua.lab4.gles.engine.render

import org.joml.Vector3f
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import ua.lab4.gles.engine.gl.Gl
import ua.lab4.gles.engine.input.ScreenRay
import ua.lab4.gles.engine.scene.Mode
import ua.lab4.gles.engine.scene.NineCubesScene
import ua.lab4.gles.engine.testing.RecordingGl

/** A probe the camera has flown past (behind the eye) costs no uniform upload in a steady frame. */
class ProbeBehindEyeTest {
    /** Counts what is sent to the marker program's uHole (location [HOLE]). */
    private class HoleWatch(private val gl: RecordingGl) : Gl by gl {
        var holeSends = 0

        override fun glUniform3f(location: Int, x: Float, y: Float, z: Float) {
            if (location == HOLE) holeSends++
            gl.glUniform3f(location, x, y, z)
        }
    }

    @Test
    fun `steady frames with the probe behind the eye do not re-send the hole uniform`() {
        val recording = RecordingGl().apply { uniformLocation = { if (it == "uHole") HOLE else 1 } }
        val gl = HoleWatch(recording)
        val renderer = LightingRenderer(gl).apply {
            onSurfaceCreated()
            onSurfaceChanged(1080, 2400)
        }
        val lab = renderer.lab
        lab.select(Mode.NINE_CUBES)
        val xy = FloatArray(2)
        val front = Vector3f(0f, 0f, NineCubesScene.SPACING + NineCubesScene.HALF_SIZE)
        assertTrue(ScreenRay().project(lab.viewProjection, front, lab.width, lab.height, xy))
        assertTrue(lab.probeAt(xy[0], xy[1]))
        val cubes = lab.scene as NineCubesScene
        cubes.camera.set(0f, 0f, -10f, 0f, 0f) // looking along -z: the probed face is behind
        lab.update(0.0)
        renderer.drawFrame(0.0)
        renderer.drawFrame(0.0)
        assertTrue(renderer.probeShown, "its numbers are still computed")
        gl.holeSends = 0
        repeat(3) { renderer.drawFrame(0.0) }
        assertEquals(0, gl.holeSends, "uHole re-sent")
    }

    private companion object {
        const val HOLE = 77
    }
}
