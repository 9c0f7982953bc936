package ua.lab4.gles.app

import android.view.MotionEvent
import org.joml.Vector3f
import org.junit.Assert.assertEquals
import org.junit.Assert.assertFalse
import org.junit.Assert.assertTrue
import org.junit.Test
import org.junit.runner.RunWith
import org.robolectric.RobolectricTestRunner
import org.robolectric.Shadows.shadowOf
import org.robolectric.annotation.Config
import ua.lab4.gles.R
import ua.lab4.gles.app.screens.onGlThread
import ua.lab4.gles.app.screens.parkGlThread

/**
 * The workbench's point lights as a user adds, removes and selects them with ONE pointer and TalkBack: «Додати
 * світло» / «Прибрати світло N» / «Наступне світло» through the GL thread, the line that says how many and which is
 * selected, and the disabled states (1 and 4 lights, Nine Cubes) with their reasons. The colours, the height and
 * recreate: [LightsControlsTest].
 */
@RunWith(RobolectricTestRunner::class)
@Config(qualifiers = "w411dp-h914dp-port-xxhdpi")
class LightsPanelTest {
    @Test
    fun `Next light selects each light in turn with one pointer, moving none, and the colour controls follow`() =
        onLightsBench {
            assertFalse("one light: no next one", row.next.isEnabled)
            assertEquals("Next light: there is one light", row.next.contentDescription)
            tap(row.add)
            tap(row.add)
            assertEquals(2, selected())
            val before = view.onGlThread { (0 until 3).map { Vector3f(lab.scene.lights.position(it)) } }
            assertTrue(row.next.isEnabled)
            assertEquals(null, row.next.contentDescription)
            tap(row.next)
            assertEquals("after light 3 comes light 1", 0, selected())
            assertEquals("Light 1 of 3 (touched last)", row.line.text.toString())
            tap(row.next)
            assertEquals(1, selected())
            assertEquals("Light 2 of 3 (touched last)", row.line.text.toString())
            assertEquals(before, view.onGlThread { (0 until 3).map { Vector3f(lab.scene.lights.position(it)) } })
        }

    @Test
    fun `add and remove with one pointer reach the engine on the GL thread, and the panel follows`() = onLightsBench {
        assertEquals("One light", row.line.text.toString())
        assertFalse("one light: nothing to remove", row.remove.isEnabled)
        assertEquals("Remove light: light 1 always stays", row.remove.contentDescription)
        assertTrue(row.add.isEnabled)

        val release = view.parkGlThread()
        val at = row.add.width / 2f to row.add.height / 2f
        row.add.dispatchTouchEvent(touches.event(MotionEvent.ACTION_DOWN, at))
        row.add.dispatchTouchEvent(touches.event(MotionEvent.ACTION_UP, at))
        Phones.idle()
        assertEquals("not yet: the GL thread is busy", 1, lab.scene.lightCount)
        release.countDown()
        settle()
        assertEquals(2, count())
        assertEquals("the new light is the selected one", 1, selected())
        assertEquals("Light 2 of 2 (touched last)", row.line.text.toString())
        assertEquals("Remove light 2", row.remove.text.toString())
        assertTrue(row.remove.isEnabled)

        tap(row.add)
        tap(row.add)
        assertEquals(4, count())
        assertEquals("Light 4 of 4 (touched last)", row.line.text.toString())
        assertFalse("four is the most", row.add.isEnabled)
        assertEquals("Add light: the most there can be is 4", row.add.contentDescription)
        tap(row.add)
        assertEquals(4, count())

        tap(row.remove)
        assertEquals(3, count())
        assertTrue(row.add.isEnabled)
        assertEquals(null, row.add.contentDescription)
        assertEquals("Remove light 3", row.remove.text.toString())
        tap(row.remove)
        tap(row.remove)
        assertEquals(1, count())
        assertEquals("One light", row.line.text.toString())
        assertFalse(row.remove.isEnabled)
        assertEquals("Remove light", row.remove.text.toString())
    }

    @Test
    fun `in nine cubes the light is the camera's, both buttons disabled, and TalkBack hears why`() =
        onLightsBench(R.id.mode_nine_cubes) {
            assertEquals("One light, the camera’s: it moves with you", row.line.text.toString())
            assertFalse(row.add.isEnabled)
            assertFalse(row.remove.isEnabled)
            assertEquals("Add light: the one light here is the camera’s", row.add.contentDescription)
            assertEquals("Remove light: the one light here is the camera’s", row.remove.contentDescription)
            activity.workbench!!.onAddLight() // even if asked, the engine adds none here
            settle()
            assertEquals(1, count())
            assertFalse(row.add.isEnabled)
            shadowOf(activity).clickMenuItem(R.id.mode_specular)
            settle()
            assertTrue("Specular can have more", row.add.isEnabled)
        }
}
