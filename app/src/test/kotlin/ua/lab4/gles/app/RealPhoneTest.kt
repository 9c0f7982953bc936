package ua.lab4.gles.app

import android.os.Bundle
import android.view.MotionEvent
import org.joml.Vector3f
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
import ua.lab4.gles.engine.camera.FlightCamera
import ua.lab4.gles.engine.lighting.ProbeReading

/**
 * What a real phone does to the app: a back swipe delivers DOWN, MOVEs, CANCEL (the gesture is undone); Back closes
 * the panel first; the screen stays on while the Pyramid turns, at 60 fps; the window resizes without a recreate;
 * the framing does not jump when the hint gains a line; the lab's snapshot is taken when saving, not per move.
 */
@RunWith(RobolectricTestRunner::class)
@Config(qualifiers = "w411dp-h914dp-port-xxhdpi")
class RealPhoneTest {
    private val touches = Touches()

    private fun started() = Robolectric.buildActivity(MainActivity::class.java).setup()

    @Test
    fun `a back swipe (DOWN, MOVE, CANCEL) leaves the light and the flight camera where they were`() {
        started().use { c ->
            val activity = c.get()
            val view = activity.glView!!
            val lab = view.engine.lab
            view.onGlThread { lab.resize(1080, 2400) }
            val light = view.onGlThread { Vector3f(lab.scene.light) }
            view.dispatchTouchEvent(touches.event(MotionEvent.ACTION_DOWN, 20f to 1200f))
            view.dispatchTouchEvent(touches.event(MotionEvent.ACTION_MOVE, 80f to 1190f))
            assertNotEquals("the drag moved it", light, view.onGlThread { Vector3f(lab.scene.light) })
            view.dispatchTouchEvent(touches.event(MotionEvent.ACTION_CANCEL, 80f to 1190f))
            assertEquals("CANCEL undid it", light, view.onGlThread { Vector3f(lab.scene.light) })
            // UP keeps what a drag did.
            view.dispatchTouchEvent(touches.event(MotionEvent.ACTION_DOWN, 500f to 1200f))
            view.dispatchTouchEvent(touches.event(MotionEvent.ACTION_MOVE, 600f to 1300f))
            view.dispatchTouchEvent(touches.event(MotionEvent.ACTION_UP, 600f to 1300f))
            assertNotEquals(light, view.onGlThread { Vector3f(lab.scene.light) })

            shadowOf(activity).clickMenuItem(R.id.mode_nine_cubes)
            fun camera() = view.onGlThread {
                (lab.scene.camera as FlightCamera).let { listOf(it.yaw, it.pitch, Vector3f(it.eye)) }
            }
            val start = camera()
            view.dispatchTouchEvent(touches.event(MotionEvent.ACTION_DOWN, 20f to 1200f))
            view.dispatchTouchEvent(touches.event(MotionEvent.ACTION_MOVE, 300f to 900f))
            assertNotEquals(start, camera())
            view.dispatchTouchEvent(touches.event(MotionEvent.ACTION_CANCEL, 300f to 900f))
            assertEquals(start, camera())
        }
    }

    @Test
    fun `Back closes the open panel first, then leaves`() {
        started().use { c ->
            val activity = c.get()
            shadowOf(activity).clickMenuItem(R.id.workbench)
            assertTrue(activity.panelOpen)
            @Suppress("DEPRECATION")
            activity.onBackPressed()
            assertFalse("the panel closed", activity.panelOpen)
            assertFalse("the app stayed", activity.isFinishing)
            @Suppress("DEPRECATION")
            activity.onBackPressed()
            assertTrue("then Back leaves", activity.isFinishing)
        }
    }

    @Test
    fun `on Android 13+ an OnBackInvokedCallback is registered only while the panel is open`() {
        // Predictive back is on (Android 16 with targetSdk 36 by default; earlier with the manifest flag): the
        // system then calls callbacks instead of onBackPressed.
        val app = org.robolectric.RuntimeEnvironment.getApplication().applicationInfo
        app.javaClass.getMethod("setEnableOnBackInvokedCallback", Boolean::class.javaPrimitiveType).invoke(app, true)
        started().use { c ->
            val activity = c.get()
            // What the activity registered (the framework's proxy keeps the list until a window takes it).
            val dispatcher = activity.onBackInvokedDispatcher
            val field = dispatcher.javaClass.getDeclaredField("mCallbacks").apply { isAccessible = true }
            fun callbacks() = (field.get(dispatcher) as List<*>).map { (it as android.util.Pair<*, *>).first }
            val before = callbacks()
            shadowOf(activity).clickMenuItem(R.id.workbench)
            val added = callbacks() - before.toSet()
            assertEquals("one callback while the panel is open", 1, added.size)
            (added.single() as android.window.OnBackInvokedCallback).onBackInvoked()
            assertFalse("the callback closed the panel", activity.panelOpen)
            assertEquals("and went away with it", before, callbacks())
        }
    }

    @Test
    fun `the screen stays on and asks for 60 fps only while the pyramid turns`() {
        started().use { c ->
            val activity = c.get()
            val view = activity.glView!!
            assertFalse(view.keepScreenOn)
            assertEquals(0f, view.wantedFrameRate)
            shadowOf(activity).clickMenuItem(R.id.mode_pyramid)
            assertTrue(view.keepScreenOn)
            assertEquals(60f, view.wantedFrameRate)
            shadowOf(activity).clickMenuItem(R.id.mode_nine_cubes)
            assertFalse(view.keepScreenOn)
            assertEquals(0f, view.wantedFrameRate)
        }
    }

    @Test
    fun `the panel follows the window's size without a recreate`() {
        started().use { c ->
            val activity = c.get()
            shadowOf(activity).clickMenuItem(R.id.workbench)
            val panel = activity.workbench!!.panel
            Phones.settle(activity)
            val tall = panel.height
            val stage = activity.stageLayout!!.height
            assertEquals(0.3, tall / stage.toDouble(), 0.01)
            Phones.resize(activity, 1233, 1500) // the split-screen divider moved
            val short = panel.height
            assertTrue("panel $tall -> $short px in a shorter window", short < tall)
            val minimum = minOf(160 * activity.resources.displayMetrics.density, 0.35f * activity.stageLayout!!.height)
            assertTrue("it keeps a usable minimum: $short px", short >= minimum - 1)
            Phones.resize(activity, 2742, 1233) // wider than high: the panel moves beside the scene
            assertTrue(activity.stageLayout!!.landscape)
            assertEquals(
                "a column the stage's height",
                activity.stageLayout!!.height,
                panel.height + activity.stageLayout!!.hintBox.height
            )
        }
    }

    @Test
    fun `the framing stays when the hint gains lines, and follows the panel`() {
        started().use { c ->
            val activity = c.get()
            val view = activity.glView!!
            val lab = view.engine.lab
            shadowOf(activity).clickMenuItem(R.id.mode_pyramid)
            Phones.settle(activity)
            val framed = view.onGlThread { lab.covered }
            val lines = activity.screen.hint.lineCount
            shadowOf(activity).clickMenuItem(R.id.probe) // the hint now says what probing does
            val terms = ProbeReading().apply { first.thetaDegrees = 12.0 }
            view.probeReadout.publish(true, terms)
            shadowOf(android.os.Looper.getMainLooper()).idleFor(java.time.Duration.ofMillis(200))
            Phones.settle(activity)
            assertNotEquals("the hint changed", lines, activity.screen.hint.lineCount)
            assertEquals("the start views did not move", framed, view.onGlThread { lab.covered })
            shadowOf(activity).clickMenuItem(R.id.workbench)
            Phones.settle(activity)
            assertNotEquals("the panel opened: framed again", framed, view.onGlThread { lab.covered })
        }
    }

    @Test
    fun `the snapshot is taken when saving, not on every move`() {
        started().use { c ->
            val activity = c.get()
            val view = activity.glView!!
            view.onGlThread { view.engine.lab.resize(1080, 2400) }
            val before = view.onGlThread { view.snapshotsTaken }
            touches.drag(view, 300f to 1200f, 700f to 1400f)
            touches.drag(view, 700f to 1400f, 400f to 1000f)
            assertEquals("no snapshot per move", before, view.onGlThread { view.snapshotsTaken })
            val light = view.onGlThread { Vector3f(view.engine.lab.scene.light) }
            val saved = Bundle()
            c.saveInstanceState(saved)
            assertEquals(before + 1, view.onGlThread { view.snapshotsTaken })
            val restored = LabStateBundle.read(saved)!!.first
            assertEquals(light.x, restored.sceneStates.getValue(restored.mode)[0], 1e-6f)
        }
    }
}
