package ua.lab4.gles.engine.render

import java.lang.management.ManagementFactory
import org.joml.Vector3f
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import ua.lab4.gles.engine.input.ScreenRay
import ua.lab4.gles.engine.lighting.LightingPreset
import ua.lab4.gles.engine.scene.Mode
import ua.lab4.gles.engine.testing.RecordingGl

/** Frames with the workbench in use (changed controls, a probe): still no allocation, no glGet, no idle uploads. */
class WorkbenchFramesTest {
    private fun started(gl: RecordingGl) = LightingRenderer(gl).apply {
        onSurfaceCreated()
        onSurfaceChanged(1080, 2400)
    }

    /** Every mode with odd controls (the full shader, a surface colour) and a probe at the view's centre object. */
    private fun probed(renderer: LightingRenderer, mode: Mode) {
        val lab = renderer.lab
        lab.select(mode)
        lab.update(0.0)
        lab.applyPreset(LightingPreset.CYAN_ON_YELLOW)
        lab.setControls(lab.scene.controls.copy(specularOn = true, ks = 0.4f))
        val xy = FloatArray(2)
        val target = Vector3f(lab.scene.objects.first().model.getTranslation(Vector3f()))
        if (mode == Mode.NINE_CUBES) target.set(0f, 0f, ua.lab4.gles.engine.scene.NineCubesScene.SPACING + 0.4f)
        if (mode == Mode.PYRAMID) target.set(0.1f, 0.55f, 0.45f)
        assertTrue(ScreenRay().project(lab.viewProjection, target, lab.width, lab.height, xy))
        assertTrue(lab.probeAt(xy[0], xy[1]), "$mode: something to probe at ${xy.toList()}")
    }

    @Test
    fun `with a probe and changed controls frames allocate nothing and ask GL nothing`() {
        val gl = RecordingGl()
        val renderer = started(gl)
        val threads = ManagementFactory.getThreadMXBean() as com.sun.management.ThreadMXBean
        for (mode in Mode.entries) {
            probed(renderer, mode)
            repeat(200) { renderer.drawFrame(it / 60f) }
            assertTrue(renderer.probeShown, "$mode: the probe is drawn")
            gl.reset()
            val before = threads.getThreadAllocatedBytes(Thread.currentThread().id)
            repeat(1000) { renderer.drawFrame(it / 60f) }
            val allocated = threads.getThreadAllocatedBytes(Thread.currentThread().id) - before
            assertTrue(allocated < 4096, "$mode allocated $allocated bytes in 1000 frames with the probe")
            assertEquals(0, gl.total("glGet"), "$mode: glGet* while drawing")
            assertEquals(0, gl.count("glBufferData") + gl.count("glCreateProgram"), "$mode: nothing built")
        }
    }

    @Test
    fun `a changed coefficient is sent once, then nothing until it changes again`() {
        val gl = RecordingGl()
        val renderer = started(gl)
        val lab = renderer.lab
        lab.select(Mode.DIFFUSE)
        renderer.drawFrame(0.0)
        renderer.drawFrame(0.0)
        gl.reset()
        renderer.drawFrame(0.0)
        assertEquals(0, gl.count("glUniform1f") + gl.count("glUniform3f"), "steady: no scalar or vec3 uniform")
        lab.setControls(lab.scene.controls.copy(ka = 0.55f))
        gl.reset()
        renderer.drawFrame(0.0)
        assertEquals(1, gl.count("glUniform1f"), "Ka only")
        assertEquals(0, gl.count("glUniform3f"))
        gl.reset()
        renderer.drawFrame(0.0)
        assertEquals(0, gl.count("glUniform1f"), "sent once")
        lab.setControls(lab.scene.controls.copy(lightColor = Vector3f(1f, 0f, 0f)))
        gl.reset()
        renderer.drawFrame(0.0)
        // The lit program's C, and the light point's own colour in the marker program.
        assertEquals(2, gl.count("glUniform3f"), "the light's colour, twice: lighting and marker")
    }

    @Test
    fun `the probe adds its four arrows over the scene, depth test off only for them`() {
        val gl = RecordingGl()
        val renderer = started(gl)
        for (mode in Mode.entries) {
            renderer.lab.select(mode)
            renderer.lab.clearProbe()
            renderer.drawFrame(0.0)
            gl.reset()
            renderer.drawFrame(0.0)
            val without = gl.count("glDrawArrays")
            probed(renderer, mode)
            renderer.drawFrame(0.0)
            gl.reset()
            renderer.drawFrame(0.0)
            assertEquals(without + 4, gl.count("glDrawArrays"), "$mode: N, L, R, V")
            assertEquals(gl.count("glDisable"), gl.count("glEnable"), "$mode: what is turned off is turned back on")
        }
    }
}
