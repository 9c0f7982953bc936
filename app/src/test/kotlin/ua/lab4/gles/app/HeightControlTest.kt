package ua.lab4.gles.app

import android.os.Build
import android.view.InputDevice
import android.view.MotionEvent
import android.view.View
import android.view.accessibility.AccessibilityNodeInfo
import org.joml.Vector3f
import org.junit.Assert.assertEquals
import org.junit.Assert.assertNotNull
import org.junit.Assert.assertTrue
import org.junit.Test
import org.junit.runner.RunWith
import org.robolectric.Robolectric
import org.robolectric.RobolectricTestRunner
import org.robolectric.Shadows.shadowOf
import org.robolectric.annotation.Config
import ua.lab4.gles.R
import ua.lab4.gles.app.screens.onGlThread
import ua.lab4.gles.engine.camera.FlightCamera

/**
 * The one-pointer height/pitch control (`height_control`): it stays out of the back gesture's zone, asks for an
 * exclusion within the platform's 200 dp, raises the light with a finger, a stylus or the mouse, undoes a cancelled
 * drag, pitches the camera in Nine Cubes, and TalkBack can read and move it. The mouse wheel on the scene is a
 * shortcut for the same.
 */
@RunWith(RobolectricTestRunner::class)
@Config(qualifiers = "w411dp-h914dp-port-xxhdpi")
class HeightControlTest {
    private fun started() = Robolectric.buildActivity(MainActivity::class.java).setup()

    /** A laid-out activity whose engine is framed at its GL view's size, and the height control beside the scene. */
    private class Stage(val activity: MainActivity, val control: View) {
        val view = activity.glView!!
        val lab = view.engine.lab

        /** The light's height now, read on the GL thread. */
        fun height() = view.onGlThread { lab.scene.light.y() }
    }

    /** Runs [check] on a started activity, [prepared] (e.g. a mode picked) before it settles. */
    private fun onStage(prepared: (MainActivity) -> Unit = {}, check: Stage.() -> Unit) = started().use { c ->
        val activity = c.get()
        prepared(activity)
        Phones.settle(activity)
        val stage = Stage(activity, activity.findViewById(R.id.height_control))
        stage.view.onGlThread { stage.lab.resize(stage.view.width, stage.view.height) }
        stage.check()
    }

    /** A one-pointer vertical drag on [view] from 3/4 of its height to 1/4, by [tool]. */
    private fun dragUp(view: View, tool: Int, end: Int = MotionEvent.ACTION_UP) {
        val touches = Touches(tool)
        val x = view.width / 2f
        view.dispatchTouchEvent(touches.event(MotionEvent.ACTION_DOWN, x to view.height * 0.75f))
        view.dispatchTouchEvent(touches.event(MotionEvent.ACTION_MOVE, x to view.height * 0.5f))
        view.dispatchTouchEvent(touches.event(MotionEvent.ACTION_MOVE, x to view.height * 0.25f))
        view.dispatchTouchEvent(touches.event(end, x to view.height * 0.25f))
    }

    @Test
    fun `it sits outside the back gesture's zone, in an exclusion of at most 200 dp`() {
        started().use { c ->
            val activity = c.get()
            val density = activity.resources.displayMetrics.density
            val gesture = (32 * density).toInt()
            Phones.settle(activity, Phones.gestureNavigation(72, 48, gesture))
            val control = activity.findViewById<View>(R.id.height_control)
            assertNotNull("a view with the id height_control", control)
            val r = Phones.bounds(control)
            val width = activity.window.decorView.width
            assertTrue("$r right of the back zone at ${width - gesture}", r.right <= width - gesture)
            assertTrue("$r at least 48 dp wide and high", r.width() >= 48 * density && r.height() >= 48 * density)
            assertTrue("$r within 200 dp", r.height() <= 200 * density + 1)
            if (Build.VERSION.SDK_INT >= Build.VERSION_CODES.Q) {
                val rects = control.systemGestureExclusionRects
                assertEquals(1, rects.size)
                assertEquals(control.width, rects[0].width())
                assertEquals(control.height, rects[0].height())
            }
            assertEquals("not over the hint", true, r.bottom <= Phones.bounds(activity.stageLayout!!.hintBox).top)
        }
    }

    @Test
    fun `a finger, a stylus or the mouse on it raises the light, and a cancelled drag is undone`() = onStage {
        var before = height()
        for (tool in listOf(MotionEvent.TOOL_TYPE_FINGER, MotionEvent.TOOL_TYPE_STYLUS, MotionEvent.TOOL_TYPE_MOUSE)) {
            dragUp(control, tool)
            val after = height()
            assertTrue("tool $tool: raised from $before to $after", after > before + 0.1f)
            before = after
        }
        val light = view.onGlThread { Vector3f(lab.scene.light) }
        dragUp(control, MotionEvent.TOOL_TYPE_FINGER, end = MotionEvent.ACTION_CANCEL)
        assertEquals("a cancelled drag changes nothing", light, view.onGlThread { Vector3f(lab.scene.light) })
    }

    @Test
    fun `in nine cubes it pitches the camera, and says so`() = onStage(
        prepared = { shadowOf(it).clickMenuItem(R.id.mode_nine_cubes) }
    ) {
        fun pitch() = view.onGlThread { (lab.scene.camera as FlightCamera).pitch }
        val before = pitch()
        dragUp(control, MotionEvent.TOOL_TYPE_STYLUS)
        assertTrue(pitch() > before)
        Phones.idle()
        assertEquals("pitch", control.contentDescription)
        val state = if (Build.VERSION.SDK_INT >= Build.VERSION_CODES.R) control.stateDescription else null
        assertEquals("pitch ${"%.0f".format(java.util.Locale.ROOT, pitch())}°", state?.toString())
    }

    @Test
    fun `TalkBack reads it as a slider with the height, and scrolls it up and down`() = onStage {
        val info = control.createAccessibilityNodeInfo()
        assertEquals("android.widget.SeekBar", info.className)
        assertEquals("height", info.contentDescription)
        val actions = info.actionList.map { it.id }
        assertTrue(actions.contains(AccessibilityNodeInfo.ACTION_SCROLL_FORWARD))
        assertTrue(actions.contains(AccessibilityNodeInfo.ACTION_SCROLL_BACKWARD))
        val before = height()
        assertTrue(control.performAccessibilityAction(AccessibilityNodeInfo.ACTION_SCROLL_FORWARD, null))
        val raised = height()
        assertTrue("raised: $before -> $raised", raised > before)
        Phones.idle()
        assertEquals("height ${"%.2f".format(java.util.Locale.ROOT, raised)}", control.stateDescription.toString())
        assertTrue(control.performAccessibilityAction(AccessibilityNodeInfo.ACTION_SCROLL_BACKWARD, null))
        assertEquals(before, height(), 1e-4f)
    }

    @Test
    fun `the mouse wheel over the scene raises and lowers the light`() = onStage {
        val before = height()
        fun wheel(notches: Float) {
            val props = MotionEvent.PointerProperties().apply { toolType = MotionEvent.TOOL_TYPE_MOUSE }
            val coords = MotionEvent.PointerCoords().apply {
                x = 500f
                y = 1000f
                setAxisValue(MotionEvent.AXIS_VSCROLL, notches)
            }
            val e = MotionEvent.obtain(
                0, 0, MotionEvent.ACTION_SCROLL, 1, arrayOf(props), arrayOf(coords), 0, 0, 1f, 1f, 0, 0,
                InputDevice.SOURCE_MOUSE, 0
            )
            assertTrue(view.dispatchGenericMotionEvent(e))
        }
        wheel(1f)
        val up = height()
        assertTrue("wheel up raises: $before -> $up", up > before)
        wheel(-1f)
        assertEquals(before, height(), 1e-4f)
    }
}
