package ua.lab4.gles.app

import java.io.File
import java.util.concurrent.TimeUnit
import java.util.zip.ZipFile
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.params.ParameterizedTest
import org.junit.jupiter.params.provider.ValueSource

/**
 * Checks the APKs Maven packaged (run by failsafe after `package`): signed, aligned, the manifest a launcher and
 * the Play Store expect, and — for the R8-shrunk release — the Activity and the renderer entry point still in the
 * dex, the shader files still in the APK and no resource looked up by a name it no longer has, so the release build
 * starts.
 */
class ApkIT {
    private val dir = File(System.getProperty("lab4.apkDir") ?: "target/android")

    @org.junit.jupiter.api.BeforeEach
    fun onlyAfterMavenPackaging() =
        org.junit.jupiter.api.Assumptions.assumeTrue(
            System.getProperty("lab4.apkDir") != null,
            "run by Maven failsafe after packaging"
        )

    private fun run(vararg command: String): String {
        val process = ProcessBuilder(*command).redirectErrorStream(true).start()
        val output = process.inputStream.bufferedReader().readText()
        assertTrue(process.waitFor(120, TimeUnit.SECONDS), "${command[0]} timed out")
        assertEquals(0, process.exitValue(), "${command.joinToString(" ")}:\n$output")
        return output
    }

    private fun apk(kind: String) = File(dir, "Lab4_GLES-$kind.apk").also { assertTrue(it.isFile, "$it was not built") }

    @ParameterizedTest
    @ValueSource(strings = ["debug", "release"])
    fun `signed, aligned, and the manifest is what the assignment asks for`(kind: String) {
        val apk = apk(kind).path
        run("apksigner", "verify", "--min-sdk-version", "28", apk)
        run("zipalign", "-c", "-p", "4", apk)
        val badging = run("aapt2", "dump", "badging", apk)
        assertTrue(badging.contains("package: name='${System.getProperty("lab4.applicationId")}'"), badging)
        assertTrue(badging.contains("sdkVersion:'${System.getProperty("lab4.minSdk")}'"), badging)
        assertTrue(badging.contains("targetSdkVersion:'${System.getProperty("lab4.targetSdk")}'"), badging)
        assertTrue(badging.contains("versionName='${System.getProperty("lab4.versionName")}'"), badging)
        assertTrue(badging.contains("uses-gl-es: '0x30002'"), badging)
        assertTrue(badging.contains("launchable-activity: name='ua.lab4.gles.app.MainActivity'"), badging)
        assertTrue(badging.contains("application-label:'Lab4_GLES'"), badging)
        // The release's resource files have short paths (aapt2 optimize, as AGP's release): res/Up.xml.
        val path = if (kind == "debug") "res/mipmap-anydpi[^']*/ic_launcher.xml" else "res/[^'/]+\\.xml"
        val icon = Regex("application: .*icon='($path)'").find(badging)?.groupValues?.get(1)
        assertTrue(icon != null, "the launcher icon is the adaptive mipmap:\n$badging")
        val layers = run("aapt2", "dump", "xmltree", "--file", icon!!, apk)
        for (element in listOf("adaptive-icon", "background", "foreground", "monochrome")) {
            assertTrue(layers.contains("E: $element"), "$icon lacks <$element>:\n$layers")
        }
        // AGP's debug build type is debuggable (so GlStartup picks the checking GL), the release is not.
        assertEquals(kind == "debug", badging.lines().any { it.trim() == "application-debuggable" }, badging)
    }

    @ParameterizedTest
    @ValueSource(strings = ["debug", "release"])
    fun `the dex keeps the Activity and the renderer entry point`(kind: String) {
        val dex = run("dexdump", apk(kind).path)
        for (cls in listOf("Lua/lab4/gles/app/MainActivity;", "Lua/lab4/gles/app/gl/GlesRenderer;")) {
            assertTrue(dex.contains("Class descriptor  : '$cls'"), "$kind dex lacks $cls")
        }
        val renderer = dex.substringAfter(
            "Class descriptor  : 'Lua/lab4/gles/app/gl/GlesRenderer;'"
        ).substringBefore("Class descriptor")
        for (method in listOf("onSurfaceCreated", "onSurfaceChanged", "onDrawFrame")) {
            assertTrue(renderer.contains("name          : '$method'"), "$kind GlesRenderer lacks $method")
        }
        val activity = dex.substringAfter(
            "Class descriptor  : 'Lua/lab4/gles/app/MainActivity;'"
        ).substringBefore("Class descriptor")
        assertTrue(activity.contains("name          : 'onCreate'"), "$kind MainActivity lacks onCreate")
    }

    @org.junit.jupiter.api.Test
    fun `the release looks up no resource by name`() {
        // aapt2 optimize keeps no resource names in the release (resources.arsc: 0_resource_name_obfuscated), so a
        // Resources.getIdentifier there finds nothing on the phone: every string is reached through R.
        val dex = run("dexdump", "-d", apk("release").path)
        assertTrue(!dex.contains("Landroid/content/res/Resources;.getIdentifier:"), "the release calls getIdentifier")
        val names = run("aapt2", "dump", "resources", apk("release").path)
        val obfuscated = names.contains("string/0_resource_name_obfuscated")
        assertTrue(obfuscated, "the release's resource names are kept (then update this test):\n$names")
    }

    @ParameterizedTest
    @ValueSource(strings = ["debug", "release"])
    fun `the shaders travel inside the APK`(kind: String) {
        ZipFile(apk(kind)).use { zip ->
            for (shader in listOf("lit.vert", "phong.frag", "point.vert", "point.frag")) {
                val entry = zip.getEntry("ua/lab4/gles/shaders/$shader")
                assertTrue(entry != null && entry.size > 0, "$kind APK lacks $shader")
            }
            val arsc = zip.getEntry("resources.arsc")
            assertEquals(java.util.zip.ZipEntry.STORED, arsc.method, "targetSdk 30+ needs resources.arsc uncompressed")
        }
    }
}
