package ua.lab4.gles.app

import android.view.MotionEvent
import android.view.View
import org.joml.Vector3f
import org.junit.Assert.assertArrayEquals
import org.junit.Assert.assertEquals
import org.junit.Assert.assertFalse
import org.junit.Assert.assertNotEquals
import org.junit.Assert.assertTrue
import org.junit.Test
import org.junit.runner.RunWith
import org.robolectric.Robolectric
import org.robolectric.RobolectricTestRunner
import org.robolectric.Shadows.shadowOf
import org.robolectric.annotation.Config
import ua.lab4.gles.R
import ua.lab4.gles.app.screens.onGlThread
import ua.lab4.gles.app.screens.parkGlThread
import ua.lab4.gles.app.workbench.SliderScale
import ua.lab4.gles.engine.input.ScreenRay
import ua.lab4.gles.engine.lighting.ColorSwatch
import ua.lab4.gles.engine.lighting.LightingPreset
import ua.lab4.gles.engine.lighting.ProbeReading
import ua.lab4.gles.engine.scene.Mode

/** The workbench panel as a user drives it: one pointer, menu, presets, swatches, the probe, rotation. */
@RunWith(RobolectricTestRunner::class)
class WorkbenchTest {
    private fun started() = Robolectric.buildActivity(MainActivity::class.java).setup()

    private fun idle() = shadowOf(android.os.Looper.getMainLooper()).idle()

    /** Lays the activity out as a 1080 × 2400 phone would, so the panel's widgets have sizes to touch. */
    private fun laidOut(activity: MainActivity) {
        val decor = activity.window.decorView
        decor.measure(
            View.MeasureSpec.makeMeasureSpec(1080, View.MeasureSpec.EXACTLY),
            View.MeasureSpec.makeMeasureSpec(2400, View.MeasureSpec.EXACTLY)
        )
        decor.layout(0, 0, 1080, 2400)
        idle()
    }

    /** A single-pointer tap (a finger, a stylus or the emulator's mouse) at [fraction] of [view]'s width. */
    private fun tapAt(view: View, fraction: Float) {
        val x = view.width * fraction
        val y = view.height / 2f
        val down = MotionEvent.obtain(0, 0, MotionEvent.ACTION_DOWN, x, y, 0)
        val up = MotionEvent.obtain(0, 50, MotionEvent.ACTION_UP, x, y, 0)
        view.dispatchTouchEvent(down)
        view.dispatchTouchEvent(up)
        idle()
    }

    @Test
    fun `the action opens the panel, a one-pointer slider move reaches the engine through the GL thread`() {
        val controller = started()
        val activity = controller.get()
        val view = activity.glView!!
        val panel = activity.workbench!!.panel
        assertEquals(View.GONE, panel.visibility)
        assertTrue(shadowOf(activity).clickMenuItem(R.id.workbench))
        assertEquals(View.VISIBLE, panel.visibility)
        laidOut(activity)

        // Hold the GL thread: the change must wait in its queue, not be made on the UI thread.
        val release = view.parkGlThread()
        val bar = panel.sliders.getValue(SliderScale.KA).bar
        assertTrue("the bar is laid out", bar.width > 0)
        tapAt(bar, 0.9f)
        val lab = view.engine.lab
        assertEquals("not yet: the GL thread is busy", 0.3f, lab.scenes.getValue(Mode.DIFFUSE).controls.ka)
        release.countDown()
        val ka = view.onGlThread { lab.scene.controls.ka }
        assertTrue("Ka from the bar: $ka", ka > 0.7f && ka <= 1f)
        assertEquals(ka, view.onGlThread { lab.scene.lighting.ka })
        val hint = activity.screen.hint.text.toString()
        assertTrue(hint, hint.contains("Cres = F(D)·(${"%.2f".format(java.util.Locale.ROOT, ka)}·Ca·Cp"))
        controller.pause().stop().destroy()
    }

    @Test
    fun `every preset, switch and swatch reaches the engine`() {
        val controller = started()
        val activity = controller.get()
        val view = activity.glView!!
        val lab = view.engine.lab
        val panel = activity.workbench!!.panel
        shadowOf(activity).clickMenuItem(R.id.mode_pyramid)
        shadowOf(activity).clickMenuItem(R.id.workbench)
        laidOut(activity)
        val defaults = lab.scenes.getValue(Mode.PYRAMID).defaultControls
        for (preset in LightingPreset.entries) {
            val before = view.onGlThread { lab.scene.controls }
            assertTrue(panel.presetButtons.getValue(preset).performClick())
            idle()
            assertEquals("$preset", preset.applyTo(before, defaults), view.onGlThread { lab.scene.controls })
        }
        val specular = view.onGlThread { lab.scene.controls.specularOn }
        panel.specular.performClick()
        idle()
        assertEquals("specular switched", !specular, view.onGlThread { lab.scene.controls.specularOn })
        if (specular) panel.specular.performClick() // back on, so the next click switches it off
        idle()
        panel.specular.performClick()
        idle()
        assertFalse("specular off", view.onGlThread { lab.scene.controls.specularOn })
        assertEquals(0f, view.onGlThread { lab.scene.lighting.ks })
        val red = panel.lightColors.buttons.first { it.second == ColorSwatch.RED.rgb }.first
        assertTrue(red.performClick())
        idle()
        assertEquals(Vector3f(2f, 0f, 0f), view.onGlThread { Vector3f(lab.scene.lighting.lightColor) })
        val own = panel.surfaceColors.buttons.first { it.second == null }.first
        own.performClick()
        idle()
        assertEquals(null, view.onGlThread { lab.scene.surfaceColor })
        // Reset goes back to the mode's own values; other modes were never touched.
        panel.presetButtons.getValue(LightingPreset.MODE_DEFAULT).performClick()
        idle()
        assertEquals(defaults, view.onGlThread { lab.scene.controls })
        assertEquals(
            lab.scenes.getValue(Mode.DIFFUSE).defaultControls,
            view.onGlThread { lab.scenes.getValue(Mode.DIFFUSE).controls }
        )
        controller.pause().stop().destroy()
    }

    @Test
    fun `the probe switch makes a drag probe instead of moving the light, and its numbers reach the hint`() {
        val controller = started()
        val activity = controller.get()
        val view = activity.glView!!
        val lab = view.engine.lab
        view.onGlThread { lab.resize(1080, 2400) }
        assertTrue(shadowOf(activity).clickMenuItem(R.id.probe))
        assertTrue(view.onGlThread { lab.probing })
        assertTrue(shadowOf(activity).optionsMenu.findItem(R.id.probe).isChecked)
        val light = view.onGlThread { Vector3f(lab.scene.light) }
        val xy = view.onGlThread {
            FloatArray(2).also { ScreenRay().project(lab.viewProjection, Vector3f(0.3f, 0f, 0.2f), 1080, 2400, it) }
        }
        Touches(MotionEvent.TOOL_TYPE_STYLUS).drag(view, xy[0] - 40f to xy[1], xy[0] to xy[1])
        assertEquals("the light stayed", light, view.onGlThread { Vector3f(lab.scene.light) })
        assertTrue(view.onGlThread { lab.scene.probe.active })
        // What GlesRenderer does after a frame: the probe's numbers go to the hint.
        val reading = ProbeReading()
        view.onGlThread { lab.scene.probe.read(lab.scene, reading) }
        val terms = reading.first
        activity.glView!!.probeReadout.publish(true, reading)
        idle()
        val hint = activity.screen.hint.text.toString()
        assertTrue(
            hint,
            hint.contains("Probe: θ ") && hint.contains("cosθ ${"%.3f".format(java.util.Locale.ROOT, terms.cosTheta)}")
        )
        assertTrue(hint, hint.contains("F(D) ${"%.3f".format(java.util.Locale.ROOT, terms.attenuation)}"))
        activity.workbench!!.onClearProbe()
        assertFalse(view.onGlThread { lab.scene.probe.active })
        controller.pause().stop().destroy()
    }

    @Test
    fun `controls, the probe, the switch and the open panel survive recreate, per mode`() {
        val controller = started()
        val first = controller.get()
        val view = first.glView!!
        val lab = view.engine.lab
        view.onGlThread { lab.resize(1080, 2400) }
        shadowOf(first).clickMenuItem(R.id.mode_specular)
        shadowOf(first).clickMenuItem(R.id.workbench)
        first.workbench!!.panel.presetButtons.getValue(LightingPreset.CYAN_ON_YELLOW).performClick()
        shadowOf(first).clickMenuItem(R.id.probe)
        val xy = view.onGlThread {
            FloatArray(2).also { ScreenRay().project(lab.viewProjection, Vector3f(0f), 1080, 2400, it) }
        }
        view.onGlThread { lab.probeAt(xy[0], xy[1]) }
        val expected = view.onGlThread { lab.snapshot() }
        view.showMode(Mode.SPECULAR) // the probe was placed directly: let the view publish its snapshot again
        view.onGlThread { }

        controller.recreate()
        val second = controller.get()
        val lab2 = second.glView!!.engine.lab
        val restored = second.glView!!.onGlThread { lab2.snapshot() }
        assertEquals(Mode.SPECULAR, restored.mode)
        assertTrue(restored.probing)
        assertTrue(second.panelOpen)
        assertEquals(View.VISIBLE, second.workbench!!.panel.visibility)
        for (mode in Mode.entries) {
            assertEquals("$mode controls", expected.controls.getValue(mode), restored.controls.getValue(mode))
            assertArrayEquals("$mode probe", expected.probes.getValue(mode), restored.probes.getValue(mode), 1e-6f)
        }
        assertNotEquals(
            lab2.scenes.getValue(Mode.SPECULAR).defaultControls,
            second.glView!!.onGlThread { lab2.scene.controls }
        )
        assertEquals("the panel shows the restored values", true, second.workbench!!.panel.diffuse.isChecked)
        controller.pause().stop().destroy()
    }

    @Test
    @Config(qualifiers = "uk")
    fun `the panel speaks Ukrainian`() {
        val controller = started()
        val panel = controller.get().workbench!!.panel
        assertEquals("Тільки дифузна", panel.presetButtons.getValue(LightingPreset.DIFFUSE_ONLY).text.toString())
        assertEquals("Дзеркальна", panel.specular.text.toString())
        assertEquals("Зонд", panel.probeSwitch.text.toString())
        controller.pause().stop().destroy()
    }
}
