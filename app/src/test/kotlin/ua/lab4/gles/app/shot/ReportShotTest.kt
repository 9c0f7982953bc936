package ua.lab4.gles.app.shot

import android.graphics.BitmapFactory
import android.os.Looper
import android.provider.MediaStore
import java.time.Duration
import org.json.JSONObject
import org.junit.Assert.assertArrayEquals
import org.junit.Assert.assertEquals
import org.junit.Assert.assertFalse
import org.junit.Assert.assertNotEquals
import org.junit.Assert.assertTrue
import org.junit.Before
import org.junit.Test
import org.junit.runner.RunWith
import org.robolectric.Robolectric
import org.robolectric.RobolectricTestRunner
import org.robolectric.Shadows.shadowOf
import org.robolectric.annotation.Config
import org.robolectric.shadows.ShadowToast
import ua.lab4.gles.R
import ua.lab4.gles.app.MainActivity
import ua.lab4.gles.app.screen.ModeUi
import ua.lab4.gles.app.screens.onGlThread
import ua.lab4.gles.app.screens.parkGlThread
import ua.lab4.gles.engine.scene.LabSnapshot
import ua.lab4.gles.engine.scene.LabSnapshotCodec
import ua.lab4.gles.engine.scene.Mode

/**
 * The menu's report shot on Android 10+ (Robolectric's SDK): what the menu offers, and the PNG + JSON pairs it
 * writes through the ContentResolver into a [FakeMediaStore]: their names, their JSON against the lab's state, a
 * failure that leaves nothing behind, a second tap while one is in progress.
 */
@RunWith(RobolectricTestRunner::class)
class ReportShotTest {
    private lateinit var store: FakeMediaStore

    @Before
    fun registerMediaStore() {
        store = Robolectric.buildContentProvider(FakeMediaStore::class.java).create(MediaStore.AUTHORITY).get()
    }

    private fun started() = Robolectric.buildActivity(MainActivity::class.java).setup()

    /** Picks the menu's shot and waits until it is saved or has failed; the toast's text. */
    private fun shoot(activity: MainActivity): String {
        assertTrue(shadowOf(activity).clickMenuItem(R.id.report_shot))
        awaitShot(activity.reportShot!!)
        return ShadowToast.getTextOfLatestToast()
    }

    private fun rowValue(name: String, column: String) = store.rows.values
        .single { it.values.getAsString(MediaStore.MediaColumns.DISPLAY_NAME) == name }.values.getAsString(column)

    @Test
    fun `the menu offers the shot under its id, with a longer label for TalkBack`() {
        started().use { c ->
            val item = shadowOf(c.get()).optionsMenu.findItem(R.id.report_shot)
            assertEquals("Shot for the report", item.title.toString())
            assertEquals(
                "Shot for the report: save the screen and its parameters to Documents/Lab4_GLES",
                item.contentDescription.toString()
            )
            assertTrue(item.isVisible && item.isEnabled && item.icon != null)
        }
    }

    @Test
    @Config(qualifiers = "uk")
    fun `in Ukrainian the action and the toast are Ukrainian`() {
        started().use { c ->
            val item = shadowOf(c.get()).optionsMenu.findItem(R.id.report_shot)
            assertEquals("Знімок для звіту", item.title.toString())
            assertEquals(
                "Знімок для звіту: зберегти екран і його параметри в Documents/Lab4_GLES",
                item.contentDescription.toString()
            )
            assertEquals("Збережено в Documents/Lab4_GLES: diffuse-1.png і diffuse-1.json", shoot(c.get()))
        }
    }

    @Test
    fun `each shot is a published pair in Documents, named by the mode or the open workbench, n the next free`() {
        started().use { c ->
            val activity = c.get()
            assertEquals("Saved to Documents/Lab4_GLES: diffuse-1.png and diffuse-1.json", shoot(activity))
            shoot(activity)
            activity.togglePanel()
            shoot(activity)
            activity.togglePanel()
            shadowOf(activity).clickMenuItem(ModeUi.of(Mode.NINE_CUBES).menuId)
            shoot(activity)
            val pairs = listOf("diffuse-1", "diffuse-2", "workbench-1", "cubes-1")
            assertEquals(pairs.flatMap { listOf("$it.json", "$it.png") }, store.names())
            assertTrue("nothing left pending", store.rows.values.none(store::pending))
            for (row in store.rows.values) {
                assertEquals("Documents/Lab4_GLES/", row.values.getAsString(MediaStore.MediaColumns.RELATIVE_PATH))
            }
            assertEquals("image/png", rowValue("cubes-1.png", MediaStore.MediaColumns.MIME_TYPE))
            assertEquals("application/json", rowValue("cubes-1.json", MediaStore.MediaColumns.MIME_TYPE))
        }
    }

    @Test
    fun `a name the store already holds for another app moves on to the next n, never to a renamed pair`() {
        store.addOthers("diffuse-1.png", "Documents/Lab4_GLES/")
        started().use { c ->
            assertEquals("Saved to Documents/Lab4_GLES: diffuse-2.png and diffuse-2.json", shoot(c.get()))
            assertEquals(listOf("diffuse-2.json", "diffuse-2.png"), store.names())
        }
    }

    @Test
    fun `the JSON states the lab's state as the phone screens do, and the PNG is the whole window`() {
        started().use { c ->
            val activity = c.get()
            shadowOf(activity).clickMenuItem(ModeUi.of(Mode.SPECULAR).menuId)
            val gl = activity.glView!!
            val start = gl.onGlThread { gl.engine.lab.snapshot() }
            gl.onGlThread {
                // drag the light a little
                val lab = gl.engine.lab
                lab.touch(lab.width / 2f, lab.height / 2f, 1, newGesture = true)
                lab.touch(lab.width / 2f + 40f, lab.height / 2f + 30f, 1)
                lab.touch(lab.width / 2f + 40f, lab.height / 2f + 30f, 0)
            }
            shoot(activity)
            val lab = gl.onGlThread { gl.engine.lab.snapshot() }
            assertNotEquals(
                start.sceneStates.getValue(Mode.SPECULAR).toList(),
                lab.sceneStates.getValue(Mode.SPECULAR).toList()
            )
            val json = JSONObject(store.file("specular-1.json").readText())
            assertEquals("SPECULAR", json.getString("mode"))
            assertSameSnapshot(lab, LabSnapshotCodec.read(source(json.getJSONObject("snapshot")))!!)
            val decor = activity.window.decorView
            assertEquals(listOf(decor.width, decor.height), ints(json, "device"))
            val xy = IntArray(2).also { gl.getLocationInWindow(it) }
            assertEquals(listOf(xy[0], xy[1], gl.width, gl.height), ints(json, "glRect"))
            assertEquals(activity.resources.displayMetrics.density.toDouble(), json.getDouble("density"), 0.0)
            assertFalse(json.getBoolean("workbench"))
            assertTrue(json.isNull("probePixel"))
            val png = BitmapFactory.decodeFile(store.file("specular-1.png").path)
            assertEquals(listOf(decor.width, decor.height), listOf(png.width, png.height))
        }
    }

    @Test
    fun `a failed write says why in one line and leaves no file, and the next shot takes the first name`() {
        started().use { c ->
            store.failWriting = ".png"
            val message = shoot(c.get())
            assertEquals("Shot not saved: no space left on the device", message)
            assertTrue("nothing left, not even pending", store.rows.isEmpty())
            store.failWriting = null
            shoot(c.get())
            assertEquals(listOf("diffuse-1.json", "diffuse-1.png"), store.names())
        }
    }

    @Test
    fun `a second tap while a shot is in progress is ignored`() {
        started().use { c ->
            val shot = c.get().reportShot!!
            val release = c.get().glView!!.parkGlThread()
            assertTrue(shot.take())
            assertFalse("ignored while the first is in progress", shot.take())
            release.countDown()
            awaitShot(shot)
            assertEquals(listOf("diffuse-1.json", "diffuse-1.png"), store.names())
        }
    }

    @Test
    fun `a GL view that does not answer ends the shot in 5 s with one line, and its late answer writes nothing`() {
        started().use { c ->
            val shot = c.get().reportShot!!
            val release = c.get().glView!!.parkGlThread()
            assertTrue(shot.take())
            shadowOf(Looper.getMainLooper()).idleFor(Duration.ofMillis(ReportShot.ANSWER_TIMEOUT_MS))
            assertFalse(shot.inProgress)
            assertEquals("Shot not saved: the GL view did not answer within 5 s", ShadowToast.getTextOfLatestToast())
            release.countDown()
            c.get().glView!!.onGlThread { } // the late answer is posted by now
            shadowOf(Looper.getMainLooper()).idle()
            assertFalse(shot.inProgress)
            assertEquals(emptyList<String>(), store.names())
        }
    }

    private fun ints(json: JSONObject, key: String) = json.getJSONArray(key).let { a ->
        List(a.length()) { a.getInt(it) }
    }

    private fun source(o: JSONObject) = object : LabSnapshotCodec.Source {
        override fun string(key: String): String? = if (o.has(key)) o.getString(key) else null

        override fun float(key: String): Float? = if (o.has(key)) o.optDouble(key).toFloat() else null

        override fun floats(key: String): FloatArray? =
            o.optJSONArray(key)?.let { a -> FloatArray(a.length()) { a.getDouble(it).toFloat() } }

        override fun boolean(key: String): Boolean? = if (o.has(key)) o.getBoolean(key) else null
    }

    private fun assertSameSnapshot(expected: LabSnapshot, actual: LabSnapshot) {
        assertEquals(expected.mode, actual.mode)
        assertEquals(expected.probing, actual.probing)
        assertEquals(expected.controls, actual.controls)
        for ((name, pick) in listOf<Pair<String, (LabSnapshot) -> Map<Mode, FloatArray>>>(
            "scene" to { it.sceneStates },
            "probe" to { it.probes }
        )) {
            assertEquals(name, pick(expected).keys, pick(actual).keys)
            for ((mode, values) in pick(
                expected
            )) {
                assertArrayEquals("$name.$mode", values, pick(actual).getValue(mode), 0f)
            }
        }
    }
}
