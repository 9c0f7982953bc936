package ua.lab4.gles.app.check

import android.content.Intent
import android.provider.MediaStore
import android.util.Log
import android.widget.TextView
import java.io.IOException
import org.json.JSONObject
import org.junit.Assert.assertEquals
import org.junit.Assert.assertFalse
import org.junit.Assert.assertNull
import org.junit.Assert.assertTrue
import org.junit.Before
import org.junit.Test
import org.junit.runner.RunWith
import org.robolectric.Robolectric
import org.robolectric.RobolectricTestRunner
import org.robolectric.RuntimeEnvironment
import org.robolectric.Shadows.shadowOf
import org.robolectric.android.controller.ActivityController
import org.robolectric.annotation.Config
import org.robolectric.shadows.ShadowLog
import org.robolectric.shadows.ShadowToast
import ua.lab4.gles.R
import ua.lab4.gles.app.MainActivity
import ua.lab4.gles.app.screens.onGlThread
import ua.lab4.gles.app.screens.parkGlThread
import ua.lab4.gles.app.shot.FakeMediaStore
import ua.lab4.gles.app.shot.ShotFolder
import ua.lab4.gles.engine.check.Verdict

/**
 * The menu's «Перевірити пристрій» under Robolectric (GL is a no-op here, so a [FakeSession] stands in for the
 * engine's check through the action's [CheckStarter]): the menu item in both languages, a tap that runs the check
 * on the GL thread and a second tap ignored, the result screen, the JSON + PNG saved through the MediaStore like a
 * report shot, the one log line, and the failure paths (context lost, app paused, a failed write): one line each
 * and nothing saved. The intent's extra starts it, also on a running activity.
 */
@RunWith(RobolectricTestRunner::class)
class DeviceCheckActionTest {
    private lateinit var store: FakeMediaStore

    @Before
    fun registerMediaStore() {
        store = Robolectric.buildContentProvider(FakeMediaStore::class.java).create(MediaStore.AUTHORITY).get()
        ShadowLog.clear()
    }

    private fun started(): ActivityController<MainActivity> = Robolectric.buildActivity(
        MainActivity::class.java
    ).setup()

    /** Gives [activity] an action whose starter hands out [session] (and counts the starts). */
    private fun install(activity: MainActivity, session: FakeSession, folder: (() -> ShotFolder)? = null): IntArray {
        val starts = IntArray(1)
        val starter = CheckStarter {
            starts[0]++
            session
        }
        activity.deviceCheck = if (folder == null) {
            DeviceCheckAction(activity, activity.glView!!, starter)
        } else {
            DeviceCheckAction(activity, activity.glView!!, starter, folder)
        }
        return starts
    }

    private fun names() = store.rows.values.map { it.values.getAsString(MediaStore.MediaColumns.DISPLAY_NAME) }

    @Test
    fun `the menu offers the check under its own name, which TalkBack reads`() {
        started().use { c ->
            val item = shadowOf(c.get()).optionsMenu.findItem(R.id.check_device)
            assertEquals("Check this device", item.title.toString())
            assertTrue(item.isVisible && item.isEnabled)
            assertNull("no icon: it stays in the ⋮ menu", item.icon)
        }
    }

    @Test
    @Config(qualifiers = "uk")
    fun `in Ukrainian the action, the screen and the saved toast are Ukrainian`() {
        started().use { c ->
            val activity = c.get()
            assertEquals("Перевірити пристрій", shadowOf(activity).optionsMenu.findItem(R.id.check_device).title)
            install(activity, FakeSession())
            assertTrue(shadowOf(activity).clickMenuItem(R.id.check_device))
            assertEquals("verdict: PASS", awaitCheckLine())
            assertTrue(texts(activity.deviceCheck!!.dialog!!.window!!.decorView).contains("ПРОЙДЕНО"))
            assertTrue(texts(activity.deviceCheck!!.dialog!!.window!!.decorView).any { "PASS  Повершинно: " in it })
            assertEquals(
                "Збережено в Documents/Lab4_GLES: device-check-1.png і device-check-1.json",
                ShadowToast.getTextOfLatestToast()
            )
        }
    }

    @Test
    fun `a tap runs the check on the GL thread, shows the verdict first and saves the pair`() {
        started().use { c ->
            val activity = c.get()
            val session = FakeSession(fakeResult(Verdict.FAIL))
            install(activity, session)
            assertTrue(shadowOf(activity).clickMenuItem(R.id.check_device))
            assertEquals("verdict: FAIL", awaitCheckLine())
            assertEquals(Log.INFO, ShadowLog.getLogsForTag(DeviceCheckAction.TAG).single().type)
            assertEquals(3, session.stepped)
            assertFalse(activity.deviceCheck!!.running)
            val shown = texts(activity.deviceCheck!!.dialog!!.window!!.decorView)
            val verdict = shown.indexOf("FAIL")
            val table = shown.indexOf("Device check: FAIL")
            assertTrue("the verdict first, then the table: $shown", verdict in 0 until table)
            assertTrue("the device's GPU in the table: $shown", "GPU: Mali-G710 (ARM)" in shown)
            assertEquals(listOf("device-check-1.json", "device-check-1.png"), names())
            val json = JSONObject(store.rows.values.first().file.readText())
            assertEquals("FAIL", json.getString("verdict"))
            assertEquals(9, json.getJSONArray("cases").getJSONObject(0).getInt("maxDelta"))
            assertTrue(store.rows.values.all { it.values.getAsInteger(MediaStore.MediaColumns.IS_PENDING) == 0 })
        }
    }

    @Test
    fun `a second tap while the check runs is ignored`() {
        started().use { c ->
            val activity = c.get()
            val starts = install(activity, FakeSession())
            val release = activity.glView!!.parkGlThread()
            assertTrue(activity.deviceCheck!!.start())
            assertFalse("ignored while running", activity.deviceCheck!!.start())
            assertTrue(shadowOf(activity).clickMenuItem(R.id.check_device))
            release.countDown()
            assertEquals("verdict: PASS", awaitCheckLine())
            assertEquals(1, starts[0])
            assertEquals(2, names().size)
        }
    }

    @Test
    fun `a context lost mid-check ends it with one line and nothing saved`() {
        started().use { c ->
            val activity = c.get()
            val session = FakeSession(steps = 5, lostAfter = 2)
            install(activity, session)
            activity.deviceCheck!!.start()
            assertEquals("verdict: ERROR the OpenGL context was lost", awaitCheckLine())
            assertEquals(false, session.stoppedAlive)
            assertEquals(
                "Check stopped: GL context lost. Nothing saved.",
                ShadowToast.getTextOfLatestToast()
            )
            assertTrue(names().isEmpty())
            assertNull(activity.deviceCheck!!.dialog)
        }
    }

    @Test
    fun `pausing the app mid-check ends it while the context is still current, nothing saved`() {
        started().use { c ->
            val activity = c.get()
            val session = FakeSession(steps = 100_000)
            install(activity, session)
            activity.deviceCheck!!.start()
            awaitFirstStep(session) // else a pause before the GL thread's first step finds no session to stop
            c.pause()
            assertEquals("verdict: ERROR the app was paused", awaitCheckLine())
            activity.glView!!.onGlThread { }
            assertEquals("deleted while the context is current", true, session.stoppedAlive)
            assertTrue(session.stepped < 100_000)
            assertEquals(
                "Check stopped: app left. Nothing saved.",
                ShadowToast.getTextOfLatestToast()
            )
            assertTrue(names().isEmpty())
            assertFalse(activity.deviceCheck!!.running)
        }
    }

    @Test
    fun `a write that fails says why in one line and leaves no row`() {
        started().use { c ->
            val activity = c.get()
            install(activity, FakeSession(), folder = { FailingFolder() })
            activity.deviceCheck!!.start()
            assertEquals("verdict: PASS", awaitCheckLine())
            assertEquals("Check not saved: the disk is full", ShadowToast.getTextOfLatestToast())
            assertTrue(names().isEmpty())
        }
    }

    @Test
    fun `the intent's extra starts the check, at launch and on a running activity`() {
        val intent = Intent(RuntimeEnvironment.getApplication(), MainActivity::class.java)
            .putExtra(DeviceCheckAction.EXTRA_CHECK_DEVICE, true)
        Robolectric.buildActivity(MainActivity::class.java, intent).setup().use { c ->
            assertTrue("waits for the GL surface's first frame", c.get().deviceCheck!!.running)
        }
        started().use { c ->
            assertFalse(c.get().deviceCheck!!.running)
            c.newIntent(intent)
            assertTrue(c.get().deviceCheck!!.running)
        }
    }

    private class FailingFolder : ShotFolder {
        override fun existingNames() = emptyList<String>()
        override fun savePair(name: String, json: String, png: (java.io.OutputStream) -> Unit) =
            throw IOException("the disk is full")
    }
}

/** Every TextView's text under [view], depth first. */
internal fun texts(view: android.view.View): List<String> = when (view) {
    is TextView -> listOf(view.text.toString())
    is android.view.ViewGroup -> (0 until view.childCount).flatMap { texts(view.getChildAt(it)) }
    else -> emptyList()
}

/** Runs the main looper until [session] has run a step on the GL thread; fails after 20 s. */
private fun awaitFirstStep(session: FakeSession) {
    val end = System.nanoTime() + 20_000_000_000L
    while (session.stepped == 0) {
        shadowOf(android.os.Looper.getMainLooper()).idle()
        check(System.nanoTime() < end) { "the check's first step did not run within 20 s" }
        Thread.sleep(1)
    }
}
